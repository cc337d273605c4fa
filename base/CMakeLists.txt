# base: text, logging, typed user errors, progress lines and the run context (the orchestrator's
# environment, read once). No numerical dependency: every other layer may use it.
add_library(asperity_base log.cpp progress.cpp run_context.cpp text.cpp)
target_include_directories(asperity_base PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>)
