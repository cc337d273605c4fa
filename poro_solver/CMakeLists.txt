# poro_solver: the poroelastic layer field library and its standalone executable.
add_library(asperity_poro analytic.cpp coupled_layer.cpp manufactured.cpp monitors.cpp poro_case.cpp poro_field.cpp
            reference_check.cpp run_case.cpp)
target_include_directories(asperity_poro PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(asperity_poro PUBLIC asperity_fem asperity_config PRIVATE asperity_coupling_binding)
add_executable(poro_solver main.cpp)
target_link_libraries(poro_solver PRIVATE asperity_poro)
