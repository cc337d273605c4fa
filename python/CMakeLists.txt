# The Python module asperity_coupling (pybind11 from Debian): the participant API with numpy
# arrays, importable from build/python after the build. Python participants (tube_solid.py) are
# copied next to the solvers in build/bin, where the orchestrator finds executables.
# Debian's python3 (the one the tests run, with its numpy), not whatever a PATH shim offers.
set(Python_EXECUTABLE ${ASPERITY_PYTHON})
find_package(Python 3 COMPONENTS Interpreter Development.Module QUIET)
if(NOT Python_FOUND)
  message(FATAL_ERROR "asperity: Python headers not found. Install them with: sudo apt-get install python3-dev")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "asperity: pybind11 not found. Install it with: sudo apt-get install pybind11-dev python3-dev")
endif()
pybind11_add_module(asperity_coupling_python NO_EXTRAS asperity_coupling.cpp)
set_target_properties(asperity_coupling_python PROPERTIES OUTPUT_NAME asperity_coupling
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(asperity_coupling_python PRIVATE asperity_coupling_binding)
configure_file(tube_solid.py ${CMAKE_BINARY_DIR}/bin/tube_solid.py COPYONLY)
