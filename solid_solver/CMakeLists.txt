# solid_solver: the solid's physics library (field, material, kernels, the case's solid bodies)
# and its app library (monitors, the coupling adapter, the standalone run); the executable links
# the app library.
add_library(asperity_solid material.cpp plane_model.cpp solid_case.cpp solid_field.cpp solid_restart.cpp
            state_transfer.cpp)
target_include_directories(asperity_solid PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(asperity_solid PUBLIC asperity_fem asperity_config)
add_library(asperity_solid_app monitors.cpp run_case.cpp solid_adapter.cpp)
target_link_libraries(asperity_solid_app PUBLIC asperity_solid asperity_app)
add_executable(solid_solver main.cpp)
target_link_libraries(solid_solver PRIVATE asperity_solid_app)
