# Runs across hosts, in a lab of network namespaces this machine builds for each test
# (tests/hosts/hosts_lab.py): root only, skipped (77) elsewhere. Each test makes its own lab.
set(lab_check ${ASPERITY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_distributed.py $<TARGET_FILE:orchestrator>)
add_test(NAME hosts_elastic_tube_over_ssh COMMAND ${lab_check} ${ASP_CASES}/coupling/elastic_tube.yaml
  ${ASP_RUNS}/hosts_tube_ssh --place fluid=h1,solid=h2)
add_test(NAME hosts_fsi1_over_ssh COMMAND ${lab_check} ${ASP_CASES}/verify/turek_hron_fsi1.yaml
  ${ASP_RUNS}/hosts_fsi1_ssh --place fluid=h1,flag=h2)
set_tests_properties(hosts_elastic_tube_over_ssh hosts_fsi1_over_ssh PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME hosts_rogue_client_refused COMMAND ${ASPERITY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_rogue.py
  $<TARGET_FILE:orchestrator> $<TARGET_FILE:rogue_peer> ${ASP_CASES}/coupling/elastic_tube.yaml
  ${ASP_RUNS}/hosts_rogue --set time.end=4)
set_tests_properties(hosts_rogue_client_refused PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME hosts_lost_host_stops_and_restarts COMMAND ${ASPERITY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_host_loss.py
  $<TARGET_FILE:orchestrator> ${ASP_CASES}/coupling/layer_on_substrate.yaml ${ASP_RUNS}/hosts_lost
  --cut-after-windows 12 --set time.end=10
  --monitor layer:leak_rate --monitor substrate:glue_settlement --rtol 1e-7)
add_test(NAME hosts_lost_host_stops_and_restarts_mpirun COMMAND ${ASPERITY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_host_loss.py
  $<TARGET_FILE:orchestrator> ${ASP_CASES}/coupling/layer_on_substrate.yaml ${ASP_RUNS}/hosts_lost_mpirun
  --cut-after-windows 12 --set time.end=10 --launcher mpirun
  --monitor layer:leak_rate --monitor substrate:glue_settlement --rtol 1e-7)
set_tests_properties(hosts_lost_host_stops_and_restarts hosts_lost_host_stops_and_restarts_mpirun
  PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME hosts_elastic_tube_over_mpirun COMMAND ${lab_check} ${ASP_CASES}/coupling/elastic_tube.yaml
  ${ASP_RUNS}/hosts_tube_mpirun --place fluid=h1,solid=h2 --launcher mpirun)
add_test(NAME hosts_fsi1_over_mpirun COMMAND ${lab_check} ${ASP_CASES}/verify/turek_hron_fsi1.yaml
  ${ASP_RUNS}/hosts_fsi1_mpirun --place fluid=h1,flag=h2 --launcher mpirun)
set_tests_properties(hosts_elastic_tube_over_mpirun hosts_fsi1_over_mpirun PROPERTIES SKIP_RETURN_CODE 77)
# Each ms of one-way latency between the hosts costs 2 ms per coupling iteration (two messages
# in turn), and nothing else changes (bench/hosts/latency.py writes the full curve).
add_test(NAME hosts_latency_costs_two_messages_per_iteration
  COMMAND ${ASPERITY_PYTHON} ${CMAKE_SOURCE_DIR}/bench/hosts/latency.py $<TARGET_FILE:orchestrator>
          --quick --end 0.2 --delays 0,1,10 --out ${ASP_RUNS}/hosts_latency)
# A timing: run alone (in the fresh-clone CI a parallel test inflated the no-delay time by 60 %).
set_tests_properties(hosts_latency_costs_two_messages_per_iteration PROPERTIES SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
add_test(NAME hosts_validate_reaches_every_host COMMAND ${ASPERITY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_hosts_validate.py
  $<TARGET_FILE:orchestrator> ${ASP_CASES}/coupling/elastic_tube.yaml ${ASP_RUNS}/hosts_validate)
set_tests_properties(hosts_validate_reaches_every_host PROPERTIES SKIP_RETURN_CODE 77)
# --hosts where it would be ignored is refused, not dropped.
asperity_failure_test(hosts_option_refused_by_sweep 2 "--hosts is for run, plan and validate. sweep takes its hosts from the case.s hosts: section"
  $<TARGET_FILE:orchestrator> sweep ${ASP_CASES}/coupling/elastic_tube.yaml --set time.end=0.1,0.2 --hosts nowhere.yaml)
