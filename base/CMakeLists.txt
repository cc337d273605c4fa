# base: text, logging, typed user errors, progress lines and the run context (the orchestrator's
# environment, read once). No numerical dependency: every other layer may use it. A shared
# library, so that every process has one set of log sinks and one run context, whichever
# libraries it loads (the installed coupling library, the Python module).
add_library(asperity_base SHARED log.cpp progress.cpp run_context.cpp text.cpp)
target_include_directories(asperity_base PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/asperity>)
set_target_properties(asperity_base PROPERTIES EXPORT_NAME base)
