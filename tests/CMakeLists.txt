# Unit tests (GoogleTest), verification cases run through the solver executables, and tests of
# the messages users see for bad input.
add_executable(asperity_unit_tests
  unit/test_dofs_assembly.cpp unit/test_expression.cpp unit/test_mesh.cpp unit/test_newton.cpp
  unit/test_schema.cpp unit/test_solid_field.cpp unit/test_solid_tangent.cpp unit/test_metrics.cpp)
target_link_libraries(asperity_unit_tests PRIVATE asperity_solid GTest::gtest_main)
add_executable(asperity_contact_tests unit/test_mortar.cpp)
target_link_libraries(asperity_contact_tests PRIVATE asperity_mortar GTest::gtest_main)
gtest_discover_tests(asperity_contact_tests DISCOVERY_TIMEOUT 60)
add_executable(asperity_poro_tests unit/test_dual.cpp unit/test_poro_material.cpp unit/test_poro_field.cpp)
target_link_libraries(asperity_poro_tests PRIVATE asperity_poro GTest::gtest_main)
gtest_discover_tests(asperity_poro_tests DISCOVERY_TIMEOUT 60)
add_executable(asperity_fluid_tests unit/test_cut_geometry.cpp unit/test_fluid_field.cpp unit/test_fluid_motion.cpp unit/test_contact_closure.cpp)
target_link_libraries(asperity_fluid_tests PRIVATE asperity_fluid GTest::gtest_main)
gtest_discover_tests(asperity_fluid_tests DISCOVERY_TIMEOUT 60)
add_executable(asperity_coupling_tests unit/test_coupling_math.cpp unit/test_coupling_inproc.cpp
  unit/test_coupling_security.cpp)
target_link_libraries(asperity_coupling_tests PRIVATE asperity_coupling_toys asperity_coupling_wire GTest::gtest_main)
target_compile_definitions(asperity_coupling_tests PRIVATE ASPERITY_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_executable(asperity_orchestrator_tests unit/test_progress_view.cpp ${CMAKE_SOURCE_DIR}/orchestrator/progress_view.cpp)
target_include_directories(asperity_orchestrator_tests PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(asperity_orchestrator_tests PRIVATE asperity::json GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(asperity_orchestrator_tests DISCOVERY_TIMEOUT 60)
gtest_discover_tests(asperity_unit_tests DISCOVERY_TIMEOUT 60)
gtest_discover_tests(asperity_coupling_tests DISCOVERY_TIMEOUT 60)

set(ASP_TOOLS ${CMAKE_CURRENT_SOURCE_DIR}/tools)
set(ASP_CASES ${CMAKE_SOURCE_DIR}/cases)
set(ASP_RUNS ${CMAKE_BINARY_DIR}/test_runs)

# asperity_case_test(NAME solver case.yaml "metric expression" ...): runs the case, checks that
# the run directory is complete (summary, log, XDMF against HDF5) and asserts each expression
# over the metrics of summary.json.
function(asperity_case_test name solver case)
  add_test(NAME ${name}
    COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/run_case.py --solver $<TARGET_FILE:${solver}>
            --case ${ASP_CASES}/${case} --out ${ASP_RUNS}/${name} ${ARGN})
endfunction()

# asperity_failure_test(NAME exit_code "message regex" command args...): the command must exit
# with this code and print a message matching the regex, and must not crash.
function(asperity_failure_test name code regex)
  add_test(NAME ${name}
    COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/expect_failure.py --exit ${code} --regex ${regex}
            -- ${ARGN})
endfunction()

add_subdirectory(solid)
add_test(NAME docs_case_format_up_to_date
  COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/compare_output.py ${CMAKE_SOURCE_DIR}/docs/case-format.md
          $<TARGET_FILE:case_docs>)
add_subdirectory(coupling)
add_subdirectory(orchestrator)
add_subdirectory(contact)
add_subdirectory(poro)
add_subdirectory(fluid)
# The coupling library for other people's codes: installed, found with find_package, linked by
# a participant outside the tree; and a Python participant swapped in from a case file.
add_test(NAME coupling_installed_package_builds_an_external_participant
  COMMAND ${ASPERITY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/install/check_installed_package.py ${CMAKE_BINARY_DIR}
          ${ASP_RUNS}/installed_package)
add_test(NAME coupling_python_participant_equals_cpp
  COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_swapped_solid.py $<TARGET_FILE:orchestrator>
          ${ASP_CASES}/coupling/elastic_tube.yaml ${ASP_RUNS}/python_participant tube_solid.py)
add_test(NAME layers_link_what_they_promise
  COMMAND ${ASPERITY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/install/check_layers.py ${CMAKE_BINARY_DIR})
add_subdirectory(fpi)
add_subdirectory(wet)

# Runs across hosts (network namespaces joined by a bridge, sshd in each; root only).
add_executable(rogue_peer hosts/rogue_peer.cpp)
target_include_directories(rogue_peer PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(rogue_peer PRIVATE asperity_coupling_wire asperity::zmq)
add_subdirectory(hosts)
