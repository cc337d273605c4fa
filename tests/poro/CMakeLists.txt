# Verification of the poro solver (issue 5). Bounds are the acceptance criteria; every run goes
# through the orchestrator so that the run directory (plots included) is checked too.
set(orch $<TARGET_FILE:orchestrator>)
set(check ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_run.py ${orch})
add_test(NAME poro_terzaghi COMMAND ${check} ${ASP_CASES}/verify/terzaghi.yaml ${ASP_RUNS}/poro_terzaghi
  --participants poro_solver --plots terzaghi.png
  --expect "summary['metrics']['p_rel_err_max'] <= 0.02"
  --expect "summary['metrics']['u_rel_err_max'] <= 0.02"
  --expect "summary['metrics']['p_overshoot'] <= 0.01"
  --expect "summary['metrics']['unstabilised_p_overshoot'] > 0.01")
add_test(NAME poro_mandel COMMAND ${check} ${ASP_CASES}/verify/mandel.yaml ${ASP_RUNS}/poro_mandel
  --participants poro_solver --plots mandel.png
  --expect "summary['metrics']['p_center_rel_err_max'] <= 0.03"
  --expect "summary['metrics']['mandel_peak_exact'] > 1.05"
  --expect "abs(summary['metrics']['mandel_peak'] - summary['metrics']['mandel_peak_exact']) <= 0.01")
add_test(NAME poro_mms COMMAND ${check} ${ASP_CASES}/verify/poro_mms.yaml ${ASP_RUNS}/poro_mms
  --participants poro_solver --plots convergence.png
  --expect "summary['metrics']['d_l2_rate'] >= 1.9" --expect "summary['metrics']['d_h1_rate'] >= 0.95"
  --expect "summary['metrics']['p_l2_rate'] >= 1.9" --expect "summary['metrics']['p_h1_rate'] >= 0.95"
  --expect "summary['metrics']['v_l2_rate'] >= 1.9")
add_test(NAME poro_layer_squeeze COMMAND ${check} ${ASP_CASES}/verify/layer_squeeze.yaml ${ASP_RUNS}/poro_layer_squeeze
  --participants poro_solver --plots leak_curve.png
  --expect "summary['metrics']['leak_rel_err_max'] <= 0.02"
  --expect "summary['metrics']['leak_levels'] == 13"
  --expect "abs(summary['metrics']['leak_rate_mid_cell'] / summary['metrics']['leak_rate'] - 1) <= 1e-6")

# Bad input: a clear message (file and line for case problems) and a non-zero exit.
set(bad ${ASP_CASES}/bad/poro)
set(poro $<TARGET_FILE:poro_solver>)
asperity_failure_test(poro_bad_porosity 2 "porosity_out_of_range.yaml:[0-9]+:[0-9]+: error: .*material.porosity = 1.2 is out of range \\(must be > 0, < 1\\)"
  ${poro} ${bad}/porosity_out_of_range.yaml --out ${ASP_RUNS}/poro_bad_porosity)
asperity_failure_test(poro_bad_permeability 2 "negative_permeability.yaml:[0-9]+:[0-9]+: error: .*material.permeability = -4.6e-10 is out of range \\(must be > 0\\)"
  ${poro} ${bad}/negative_permeability.yaml --out ${ASP_RUNS}/poro_bad_permeability)
asperity_failure_test(poro_bad_pores_close 1 "Newton did not converge.*no porosity in \\(0, 1\\) carries pore pressure.*eta = 0 removes the penalty.*hint: .*keep material.eta > 0"
  ${poro} ${bad}/pores_close.yaml --out ${ASP_RUNS}/poro_bad_pores_close)
# A layer held at one corner only: the solve says the stiffness is singular and names the layer.
asperity_failure_test(poro_bad_rotation_free 1 "hint: the first Newton step ran far away .* hold layer 'layer' along a boundary"
  ${poro} ${bad}/rotation_free.yaml --out ${ASP_RUNS}/poro_bad_rotation_free)
asperity_failure_test(poro_bad_no_outflow_value 2 "no_outflow_with_value.yaml:[0-9]+:[0-9]+: error: a no_outflow condition takes no value"
  ${poro} ${bad}/no_outflow_with_value.yaml --out ${ASP_RUNS}/poro_bad_no_outflow)
asperity_failure_test(poro_bad_pressure_values 2 "pressure_two_values.yaml:[0-9]+:[0-9]+: error: a fluid_pressure condition needs one value, got 2"
  ${poro} ${bad}/pressure_two_values.yaml --out ${ASP_RUNS}/poro_bad_pressure)
asperity_failure_test(poro_bad_boundary_name 2 "boundary_name.yaml:[0-9]+:[0-9]+: error: the mesh has no boundary named 'lefft'. did you mean 'left'"
  ${poro} ${bad}/boundary_name.yaml --out ${ASP_RUNS}/poro_bad_boundary)
asperity_failure_test(poro_bad_section_unknown 2 "section_unknown.yaml:[0-9]+:[0-9]+: error: layer 'layer' has no section 'A-B'. did you mean 'A-A'"
  ${poro} ${bad}/section_unknown.yaml --out ${ASP_RUNS}/poro_bad_section)
asperity_failure_test(poro_bad_section_outside 2 "section_outside.yaml:[0-9]+:[0-9]+: error: .*section 'A-A' does not cross the mesh"
  ${poro} ${bad}/section_outside.yaml --out ${ASP_RUNS}/poro_bad_section_outside)
asperity_failure_test(poro_bad_manufactured_mode 2 "manufactured_not_steady.yaml:[0-9]+:[0-9]+: error: the manufactured solution is stationary: it needs time.mode: steady"
  ${poro} ${bad}/manufactured_not_steady.yaml --out ${ASP_RUNS}/poro_bad_manufactured)
asperity_failure_test(poro_bad_reference_time 2 "reference_time_missed.yaml:[0-9]+:[0-9]+: error: comparison time 0.3 is not a step time.*time.hit"
  ${poro} ${bad}/reference_time_missed.yaml --out ${ASP_RUNS}/poro_bad_reference_time)
asperity_failure_test(poro_bad_energy_monitor 2 "energy_monitor.yaml:[0-9]+:[0-9]+: error: monitor 'e': energy monitors exist only for solids"
  ${poro} ${bad}/energy_monitor.yaml --out ${ASP_RUNS}/poro_bad_energy_monitor)

# Coupling readiness: the layer glued onto a stiff solid substrate (tied interface, Dirichlet-
# Neumann between poro_solver and solid_solver) leaks what the standalone layer leaks.
set_tests_properties(poro_layer_squeeze PROPERTIES FIXTURES_SETUP layer_squeeze)
add_test(NAME poro_layer_on_substrate_coupled COMMAND ${check} ${ASP_CASES}/coupling/layer_on_substrate.yaml
  ${ASP_RUNS}/poro_layer_on_substrate --participants substrate,layer
  --expect "summary['coupling']['converged_windows'] == 12")
set_tests_properties(poro_layer_on_substrate_coupled PROPERTIES FIXTURES_SETUP layer_on_substrate)
add_test(NAME poro_layer_on_substrate_equals_standalone COMMAND ${ASPERITY_PYTHON} -c
  "import csv,json,sys; a=json.load(open('${ASP_RUNS}/poro_layer_on_substrate/summary.json'))['metrics']['leak_rate']; b=[float(r['leak_rate']) for r in csv.DictReader(open('${ASP_RUNS}/poro_layer_squeeze/leak_curve.csv')) if float(r['t']) == 3][0]; d=abs(a/b-1); print('coupled vs standalone leak rate at 45 kPa:', a, b, 'relative difference', d); sys.exit(0 if d < 2e-4 else 1)")
set_tests_properties(poro_layer_on_substrate_equals_standalone PROPERTIES FIXTURES_REQUIRED "layer_squeeze;layer_on_substrate")
asperity_failure_test(poro_bad_odd_alpha 2 "odd_alpha.yaml:[0-9]+:[0-9]+: error: alpha = 7 is odd.*hint: use an even alpha"
  $<TARGET_FILE:poro_solver> ${ASP_CASES}/bad/poro/odd_alpha.yaml --out ${ASP_RUNS}/poro_bad_odd_alpha)
# The layer restarts like every participant: the tied layer continued from its state at 1.5
# levels gives the uninterrupted run's leak rate and settlement.
add_test(NAME poro_restart_equals_straight_run
  COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_restart_equal.py $<TARGET_FILE:orchestrator>
          ${ASP_CASES}/coupling/layer_on_substrate.yaml ${ASP_RUNS}/poro_restart --t1 1.5 --t2 2.5
          --participants substrate,layer --monitor layer:leak_rate --monitor substrate:glue_settlement --rtol 1e-7)
