# Coupled runs of several participant processes over ZeroMQ + Cyclone DDS (issue 3).
set(run ${ASPERITY_PYTHON} ${ASP_TOOLS}/run_coupled.py)
set(mem $<TARGET_FILE:membrane_participant>)
set(tube $<TARGET_FILE:tube_participant>)
set(cc ${ASP_CASES}/coupling)

# Linear toy: partitioned = monolithic; IQN-ILS within (interface unknowns + 2) = 8 iterations.
add_test(NAME coupling_membranes_serial_processes COMMAND ${run} --out ${ASP_RUNS}/membranes --timeout 120
  --participant patch0 "${mem} ${cc}/membranes.yaml --participant patch0 --report {report}"
  --participant patch1 "${mem} ${cc}/membranes.yaml --participant patch1 --report {report}"
  --expect "reports['patch0']['extra']['rel_error_0'] < 1e-8"
  --expect "reports['patch1']['extra']['rel_error_0'] < 1e-8"
  --expect "reports['patch0']['iterations_max'] <= 6 + 2")
# The difference to the monolithic solution follows the coupling tolerance.
foreach(tol 1e-4 1e-6 1e-8)
  add_test(NAME coupling_membranes_tolerance_${tol} COMMAND ${run} --out ${ASP_RUNS}/membranes_${tol} --timeout 120
    --participant patch0 "${mem} ${cc}/membranes.yaml --participant patch0 --report {report} --set parameters.tol=${tol} --set coupling.acceleration.type=aitken"
    --participant patch1 "${mem} ${cc}/membranes.yaml --participant patch1 --report {report} --set parameters.tol=${tol} --set coupling.acceleration.type=aitken"
    --expect "reports['patch0']['extra']['rel_error_0'] < 100 * ${tol}")
endforeach()
# Three participants, multi-coupling (one controller accelerates all data).
add_test(NAME coupling_membranes_multi_three_processes COMMAND ${run} --out ${ASP_RUNS}/membranes3 --timeout 120
  --participant patch0 "${mem} ${cc}/membranes3.yaml --participant patch0 --report {report}"
  --participant patch1 "${mem} ${cc}/membranes3.yaml --participant patch1 --report {report}"
  --participant patch2 "${mem} ${cc}/membranes3.yaml --participant patch2 --report {report}"
  --expect "reports['patch0']['extra']['rel_error_0'] < 1e-8"
  --expect "reports['patch1']['extra']['rel_error_1'] < 1e-8"
  --expect "reports['patch2']['extra']['rel_error_1'] < 1e-8")

# Elastic tube: serial and parallel IQN-ILS converge every window and agree with each other.
foreach(scheme serial-implicit parallel-implicit)
  add_test(NAME coupling_tube_${scheme} COMMAND ${run} --out ${ASP_RUNS}/tube_${scheme} --timeout 300
    --participant fluid "${tube} ${cc}/elastic_tube.yaml --participant fluid --report {report} --set coupling.scheme=${scheme}"
    --participant solid "${tube} ${cc}/elastic_tube.yaml --participant solid --report {report} --set coupling.scheme=${scheme}"
    --expect "reports['solid']['windows'] == 100"
    --expect "reports['solid']['iterations_max'] < 40")
  set_tests_properties(coupling_tube_${scheme} PROPERTIES FIXTURES_SETUP tube_${scheme})
endforeach()
add_test(NAME coupling_tube_schemes_agree COMMAND ${ASPERITY_PYTHON} -c
  "import json,sys; a=json.load(open('${ASP_RUNS}/tube_serial-implicit/fluid.json'))['extra']['pressure']; b=json.load(open('${ASP_RUNS}/tube_parallel-implicit/fluid.json'))['extra']['pressure']; d=max(abs(x-y) for x,y in zip(a,b))/max(abs(x) for x in a); print('max relative pressure difference', d); sys.exit(0 if d < 1e-3 else 1)")
set_tests_properties(coupling_tube_schemes_agree PROPERTIES FIXTURES_REQUIRED "tube_serial-implicit;tube_parallel-implicit")

# Killing a participant mid-run: the others exit non-zero within 10 s, naming it.
foreach(victim fluid solid)
  add_test(NAME coupling_kill_${victim} COMMAND ${run} --out ${ASP_RUNS}/kill_${victim} --timeout 120
    --kill ${victim} --kill-after 1.5 --expect-lost ${victim}
    --participant fluid "${tube} ${cc}/elastic_tube.yaml --participant fluid --set time.end=60"
    --participant solid "${tube} ${cc}/elastic_tube.yaml --participant solid --set time.end=60")
endforeach()

# Participants given different coupling sections refuse to run together.
add_test(NAME coupling_config_mismatch COMMAND ${run} --out ${ASP_RUNS}/mismatch --timeout 60
  --expect-lost patch0
  --participant patch0 "${mem} ${cc}/membranes.yaml --participant patch0 --set coupling.window=0.5"
  --participant patch1 "${mem} ${cc}/membranes.yaml --participant patch1")
set_tests_properties(coupling_config_mismatch PROPERTIES
  PASS_REGULAR_EXPRESSION "patch1.*uses a different coupling configuration")

# solid_solver as participants: two blocks glued Dirichlet-Neumann equal the single body.
asperity_case_test(coupling_tied_blocks_monolithic_reference solid_solver coupling/tied_blocks_monolithic.yaml)
add_test(NAME coupling_tied_blocks_partitioned
  COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_run.py $<TARGET_FILE:orchestrator> ${cc}/tied_blocks.yaml
          ${ASP_RUNS}/tied_blocks --participants lower,upper
          --expect "summary['coupling']['converged_windows'] == 2")
set_tests_properties(coupling_tied_blocks_monolithic_reference PROPERTIES FIXTURES_SETUP tied_mono)
set_tests_properties(coupling_tied_blocks_partitioned PROPERTIES FIXTURES_SETUP tied_part)
add_test(NAME coupling_tied_blocks_equal_monolithic COMMAND ${ASPERITY_PYTHON} -c
  "import json,sys; a=json.load(open('${ASP_RUNS}/tied_blocks/summary.json'))['metrics']; b=json.load(open('${ASP_RUNS}/coupling_tied_blocks_monolithic_reference/summary.json'))['metrics']; d=max(abs(a['tip_'+k]-b['tip_'+k])/abs(b['tip_'+k]) for k in ('ux','uy')); print('partitioned vs monolithic tip displacement, relative difference', d); sys.exit(0 if d < 1e-8 else 1)")
set_tests_properties(coupling_tied_blocks_equal_monolithic PROPERTIES FIXTURES_REQUIRED "tied_mono;tied_part")
# What a field solver cannot exchange is refused before it meets its peers, naming what it can.
asperity_failure_test(coupling_bad_solid_reads_porosity 1
  "solid_solver cannot read 'porosity' \\(data 'glue_force' on 'top'\\). it reads displacement, force"
  $<TARGET_FILE:solid_solver> ${ASP_CASES}/bad/coupling/solid_reads_porosity.yaml --participant lower)
asperity_failure_test(coupling_bad_misspelt_quantity 2
  "misspelt_quantity.yaml:[0-9]+:[0-9]+: error: 'displacment' is not a valid value .*did you mean 'displacement'"
  $<TARGET_FILE:orchestrator> validate ${ASP_CASES}/bad/coupling/misspelt_quantity.yaml)
# Robin ties (docs/coupling.md): the springs belong to a solid, and only the springs' anchor is
# read back by its writer.
asperity_failure_test(coupling_bad_robin_on_layer 2
  "robin_on_layer.yaml:[0-9]+:[0-9]+: error: interface 'glue_s2' has robin_stiffness, but its force 'bottom_force' is read by 'layer', a poro body: only a solid has Robin springs"
  $<TARGET_FILE:orchestrator> validate ${ASP_CASES}/bad/coupling/robin_on_layer.yaml)
asperity_failure_test(coupling_bad_read_back_without_robin 2
  "read_back_without_robin.yaml:[0-9]+:[0-9]+: error: data 'top_displacement' lists its writer 's1' among its readers"
  $<TARGET_FILE:orchestrator> validate ${ASP_CASES}/bad/coupling/read_back_without_robin.yaml)
# A fluid reads only the broker's active flags from a contact pair (they close active zones).
asperity_failure_test(coupling_bad_fluid_reads_contact_force 1
  "coupling data 'block_force' on contact interface 'touch' goes to fluid 'fluid': a fluid reads only the broker's active flags there"
  $<TARGET_FILE:fluid_solver> ${ASP_CASES}/bad/coupling/fluid_reads_contact_force.yaml --participant fluid)
