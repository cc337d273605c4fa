# Contact (issue 8): mortar patch test, several pairs, Hertz, lift-off, the monolithic reference,
# bad input. Every run is solid_solver participants plus contact_broker through the orchestrator.
set(orch $<TARGET_FILE:orchestrator>)
set(check ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_run.py ${orch})
add_test(NAME contact_patch_test COMMAND ${check} ${ASP_CASES}/verify/contact_patch.yaml ${ASP_RUNS}/contact_patch
  --participants lower,upper,contact
  --expect "summary['metrics']['touch_pressure_spread'] <= 1e-6"
  --expect "abs(summary['metrics']['touch_peak_pressure'] / (1000 * 0.002 / (1 - 0.3**2)) - 1) < 0.01")
add_test(NAME contact_two_pairs_one_broker COMMAND ${check} ${ASP_CASES}/verify/contact_pairs.yaml ${ASP_RUNS}/contact_pairs
  --participants lower_a,upper_a,lower_b,upper_b,contact
  --expect "summary['metrics']['a_pressure_spread'] <= 1e-6"
  --expect "summary['metrics']['b_pressure_spread'] <= 1e-6"
  --expect "abs(summary['metrics']['b_peak_pressure'] / summary['metrics']['a_peak_pressure'] - 2) < 0.01")
add_test(NAME contact_hertz_run COMMAND ${check} ${ASP_CASES}/verify/hertz.yaml ${ASP_RUNS}/contact_hertz
  --participants block,cylinder,contact)
set_tests_properties(contact_hertz_run PROPERTIES FIXTURES_SETUP hertz)
add_test(NAME contact_hertz_against_theory
  COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_hertz.py ${ASP_RUNS}/contact_hertz 1000 0.3 1000 0.3 1 --max-error 0.05)
set_tests_properties(contact_hertz_against_theory PROPERTIES FIXTURES_REQUIRED hertz)
add_test(NAME contact_liftoff_run COMMAND ${check} ${ASP_CASES}/verify/contact_liftoff.yaml ${ASP_RUNS}/contact_liftoff
  --participants block,cylinder,contact --expect "summary['coupling']['converged_windows'] == 8")
set_tests_properties(contact_liftoff_run PROPERTIES FIXTURES_SETUP liftoff)
add_test(NAME contact_liftoff_active_set_grows_then_empties
  COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_liftoff.py ${ASP_RUNS}/contact_liftoff)
set_tests_properties(contact_liftoff_active_set_grows_then_empties PROPERTIES FIXTURES_REQUIRED liftoff)
add_test(NAME contact_partitioned_converges_to_monolithic
  COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_contact_tolerance.py ${orch} $<TARGET_FILE:contact_monolithic>
          ${ASP_CASES}/verify/hertz.yaml ${ASP_RUNS}/contact_tolerance --positions block_position,cylinder_position
          --set bodies.block.mesh.file=../meshes/hertz_block_coarse.msh
          --set bodies.cylinder.mesh.file=../meshes/hertz_cylinder_coarse.msh)
add_test(NAME contact_monolithic_hertz COMMAND $<TARGET_FILE:contact_monolithic> ${ASP_CASES}/verify/hertz.yaml
  --out ${ASP_RUNS}/contact_monolithic_hertz)
set_tests_properties(contact_monolithic_hertz PROPERTIES FIXTURES_SETUP hertz_mono)
add_test(NAME contact_monolithic_hertz_against_theory
  COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_hertz.py ${ASP_RUNS}/contact_monolithic_hertz 1000 0.3 1000 0.3 1)
set_tests_properties(contact_monolithic_hertz_against_theory PROPERTIES FIXTURES_REQUIRED hertz_mono)
asperity_failure_test(contact_bad_interpenetrating 1 "interface 'touch': 'lower' and 'upper' interpenetrate at the start by up to 0.02"
  ${orch} run ${ASP_CASES}/bad/contact/interpenetrating.yaml --out ${ASP_RUNS}/contact_bad_interpenetrating --force)
# The broker restarts like every participant: lift-off continued from its state at full load
# (t = 1, contact active) gives the uninterrupted run's contact force and active width.
add_test(NAME contact_restart_equals_straight_run
  COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_restart_equal.py ${orch} ${ASP_CASES}/verify/contact_liftoff.yaml
          ${ASP_RUNS}/contact_restart --t1 1.0 --t2 1.5 --participants block,cylinder,contact
          --monitor contact:touch_force --monitor contact:touch_active_width --rtol 1e-6)
# The broker's interface Newton refuses a set-up it cannot pair (docs/contact.md).
asperity_failure_test(contact_newton_needs_both_compliances 1
  "interface 'touch': the broker's interface Newton .* needs the compliance of both bodies.*add \\{name: upper_compliance"
  ${orch} run ${ASP_CASES}/bad/contact/newton_one_compliance.yaml --out ${ASP_RUNS}/contact_newton_one_compliance --force)
asperity_failure_test(contact_newton_needs_forces_read_back 1
  "needs the forces the bodies solved with: add the broker to the readers of 'upper_force' \\(to: \\[upper, contact\\]\\)"
  ${orch} run ${ASP_CASES}/bad/contact/newton_forces_not_read_back.yaml --out ${ASP_RUNS}/contact_newton_no_read_back --force)
asperity_failure_test(contact_newton_is_the_acceleration 1
  "is the coupling's acceleration itself: set coupling.acceleration.type: none"
  ${orch} run ${ASP_CASES}/verify/contact_patch.yaml --out ${ASP_RUNS}/contact_newton_accelerated --force
  --set coupling.acceleration.type=iqn-ils)
asperity_failure_test(contact_newton_needs_position_measures 1
  "needs a convergence measure on 'lower_position': the multipliers alone stop changing every other iteration"
  ${orch} run ${ASP_CASES}/verify/contact_patch.yaml --out ${ASP_RUNS}/contact_newton_lambda_only --force
  --set "coupling.convergence=[{data: lambda, relative: 1.0e-10}]")
# The monolithic reference's Jacobian against central differences (dry patch: 3e-10 measured).
add_test(NAME contact_monolithic_jacobian_matches_finite_differences
  COMMAND $<TARGET_FILE:contact_monolithic> ${ASP_CASES}/verify/contact_patch.yaml
          --out ${ASP_RUNS}/contact_monolithic_jacobian --check-jacobian 1e-6)
asperity_failure_test(contact_newton_refuses_huge_surfaces 1
  "data 'lower_compliance' is a compliance over mesh 'lower_top' of 1601 nodes: 82 MB, and square data takes at most 1500 nodes. remove the compliance data"
  ${orch} run ${ASP_CASES}/verify/contact_patch.yaml --out ${ASP_RUNS}/contact_newton_huge --force
  --set "bodies.lower.mesh.cells=[1600, 1]")
# Lift-off window by window against the monolithic Newton (active sets 3, 5, 7, 7, 5, 3, 0, 0 in
# both): contact force 2.7e-10 of its largest value measured.
add_test(NAME contact_liftoff_equals_monolithic
  COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_contact_monolithic.py ${orch} $<TARGET_FILE:contact_monolithic>
          ${ASP_CASES}/verify/contact_liftoff.yaml ${ASP_RUNS}/contact_liftoff_monolithic --max-diff 1e-6)
asperity_failure_test(contact_newton_compliance_components 1
  "reads compliance 'upper_compliance' with 1 components per node: a compliance over nodal forces has components: 2"
  ${orch} run ${ASP_CASES}/bad/contact/newton_compliance_components.yaml --out ${ASP_RUNS}/contact_newton_components --force)
asperity_failure_test(contact_newton_refuses_backtracks 1
  "pairs the forces it sent with the positions they produced, which a backtracked iterate breaks: set coupling.iterate_backtracks: 0"
  ${orch} run ${ASP_CASES}/verify/contact_patch.yaml --out ${ASP_RUNS}/contact_newton_backtracks --force
  --set coupling.iterate_backtracks=2)
asperity_failure_test(contact_newton_needs_one_step_per_window 1
  "needs one body step per coupling window \\(its compliance is a step's\\): set time.step to coupling.window"
  ${orch} run ${ASP_CASES}/verify/contact_patch.yaml --out ${ASP_RUNS}/contact_newton_substeps --force
  --set time.step=0.5)
