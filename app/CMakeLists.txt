# app: the drivers every solver executable shares: the command line, the standalone time loop and
# studies, and the coupling participant driver (restart files, monitors, output, reports).
add_library(asperity_app participant_driver.cpp standalone_main.cpp standalone_run.cpp)
target_include_directories(asperity_app PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(asperity_app PUBLIC asperity_coupling_binding asperity_config asperity_fem asperity::json)
