# orchestrator: validate, plan, run, plot and sweep cases; launches only the participants a scene
# needs and follows them.
add_executable(orchestrator main.cpp coupled_report.cpp hosts.cpp launcher.cpp plan.cpp progress_view.cpp remote.cpp restart.cpp run.cpp sweep.cpp)
target_include_directories(orchestrator PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(orchestrator PRIVATE ASPERITY_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(orchestrator PRIVATE asperity_coupling_binding asperity::json)
