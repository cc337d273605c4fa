# config: case files (schema, validation with file/line messages, overrides) and run directories.
add_library(asperity_config case_checks.cpp case_file.cpp case_mesh.cpp contact_gap.cpp case_schema.cpp case_values.cpp fluid_schema.cpp hosts_schema.cpp metrics.cpp monitor_spec.cpp resources.cpp run_dir.cpp schema.cpp time_grid.cpp)
target_include_directories(asperity_config PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(asperity_config PUBLIC asperity_fem asperity::yaml asperity::json)
add_executable(case_docs case_docs.cpp)
target_link_libraries(case_docs PRIVATE asperity_config)
