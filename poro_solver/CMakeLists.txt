# poro_solver: the poroelastic layer's physics library (field, kernels, material, the case's
# layers, reference solutions) and its app library (monitors, the coupling adapter, the standalone
# run); the executable links the app library.
add_library(asperity_poro analytic.cpp manufactured.cpp poro_case.cpp poro_field.cpp poro_interface.cpp poro_restart.cpp
            reference_check.cpp)
target_include_directories(asperity_poro PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(asperity_poro PUBLIC asperity_fem asperity_config)
add_library(asperity_poro_app monitors.cpp poro_adapter.cpp run_case.cpp)
target_link_libraries(asperity_poro_app PUBLIC asperity_poro asperity_app)
add_executable(poro_solver main.cpp)
target_link_libraries(poro_solver PRIVATE asperity_poro_app)
