# solid_solver: the solid field library and its standalone executable.
add_library(asperity_solid coupled_body.cpp material.cpp monitors.cpp plane_model.cpp solid_field.cpp solid_restart.cpp state_transfer.cpp solid_case.cpp run_case.cpp)
target_include_directories(asperity_solid PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(asperity_solid PUBLIC asperity_fem asperity_config PRIVATE asperity_coupling_binding)
add_executable(solid_solver main.cpp)
target_link_libraries(solid_solver PRIVATE asperity_solid)
