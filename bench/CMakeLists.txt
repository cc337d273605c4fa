# Benchmarks: built with the project, run by hand (they are not tests). See bench/README.md.
add_executable(bench_solid_assembly solid_assembly/main.cpp)
target_link_libraries(bench_solid_assembly PRIVATE asperity_solid)
add_executable(bench_coupling coupling/main.cpp)
target_link_libraries(bench_coupling PRIVATE asperity_coupling)
add_executable(bench_contact contact/main.cpp)
target_link_libraries(bench_contact PRIVATE asperity_mortar)
add_executable(bench_poro poro/main.cpp)
target_link_libraries(bench_poro PRIVATE asperity_poro)
