# base: text, logging, typed user errors, progress lines and the run context (the orchestrator's
# environment, read once). No numerical dependency: every other layer may use it. A shared
# library, so that every process has one set of log sinks and one run context, whichever
# libraries it loads (the installed coupling library, the Python module).
# The commit the build was configured from, for --version (re-read when CMake runs again).
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE ASPERITY_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT ASPERITY_GIT_COMMIT)
  set(ASPERITY_GIT_COMMIT "unknown")
endif()
configure_file(version_info.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/base/version_info.hpp @ONLY)
add_library(asperity_base SHARED log.cpp progress.cpp run_context.cpp text.cpp version.cpp)
target_include_directories(asperity_base PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_include_directories(asperity_base PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/asperity>)
set_target_properties(asperity_base PROPERTIES EXPORT_NAME base)
