# Verification of the solid solver (issue 2). Bounds are the acceptance criteria.
asperity_case_test(solid_mms solid_solver verify/solid_mms.yaml
  --expect "l2_rate >= 1.9" --expect "h1_rate >= 0.95" --expect "l2_rate_32 >= 1.9")
asperity_case_test(solid_cook_membrane solid_solver verify/cook_membrane.yaml
  --expect "tip_uy_rel_err <= 0.01"
  --expect "abs(fbar16_tip_uy / fbar64_tip_uy - 1) <= 0.03"
  --expect "q1locked16_tip_uy < 0.5 * fbar64_tip_uy"
  --expect "ps8_tip_uy < ps16_tip_uy < ps32_tip_uy < tip_uy"
  --expect "abs(gmsh16_tip_uy - ps16_tip_uy) <= 1e-9 * ps16_tip_uy")
asperity_case_test(solid_beam_vibration solid_solver verify/beam_vibration.yaml
  --expect "period_rel_err <= 0.02" --expect "energy_drift <= 0.01")
# The FSI benchmark's flag under gravity in one load step (Turek & Hron 2006): the references
# within 1 % on the case's mesh, second order under refinement, the Richardson-extrapolated
# r = 2/4 values within 1 %; no step halving (the residual line search needed more than 4).
asperity_case_test(solid_turek_hron_csm1 solid_solver verify/turek_hron_csm1.yaml
  --expect "uy_A_rel_error <= 0.01" --expect "ux_A_rel_error <= 0.01"
  --expect "math.log2((r1_uy_A - uy_A) / (uy_A - r4_uy_A)) >= 1.8"
  --expect "abs((r4_uy_A + (r4_uy_A - uy_A) / 3) / -6.6429e-2 - 1) <= 0.005"
  --expect "abs((r4_ux_A + (r4_ux_A - ux_A) / 3) / -7.187e-3 - 1) <= 0.01"
  --expect "abs(csm2_uy_A / -1.6970e-2 - 1) <= 0.01" --expect "abs(csm2_ux_A / -4.690e-4 - 1) <= 0.01"
  --expect "step_cutbacks == 0 and r1_step_cutbacks == 0 and r4_step_cutbacks == 0")

# The same flag swinging under suddenly applied gravity (CSM3): the solid's dynamics, which set
# the FSI frequencies. On 140 x 8 cells (r = 1): frequency +0.28 %, uy_A amplitude -1.7 %, uy_A
# middle +0.3 % (docs/verification.md has r = 2 and 4).
asperity_case_test(solid_turek_hron_csm3 solid_solver verify/turek_hron_csm3.yaml --set parameters.r=1
  --expect "abs(1 / uy_A_period / 1.0995 - 1) <= 0.01"
  --expect "abs(uy_A_amplitude / 65.160e-3 - 1) <= 0.02"
  --expect "abs((uy_A_max + uy_A_min) / 2 / -63.607e-3 - 1) <= 0.02"
  --expect "abs((ux_A_max - ux_A_min) / 2 / 14.305e-3 - 1) <= 0.02")

# Rigid rotation by 180 degrees in 12 steps, nu 0.49 ... 0.4999, plain Q1 and F-bar, and in one
# step: the tangent predictor starts every step from the rotated state (issue 21: the start with
# only the boundary moved failed from nu = 0.495 on).
asperity_case_test(solid_rigid_rotation solid_solver verify/rigid_rotation.yaml
  --expect "max(v for k, v in m.items() if k.endswith('l2_error')) <= 1e-12"
  --expect "len([k for k in m if k.endswith('l2_error')]) == 9"
  --expect "max(v for k, v in m.items() if k.endswith('step_cutbacks')) == 0")

# Bad input: each ends with a clear message and a non-zero exit, never a crash.
set(bad ${ASP_CASES}/bad)
asperity_failure_test(solid_bad_unknown_key 2 "unknown_key.yaml:[0-9]+:[0-9]+: error: unknown key 'densty'.*did you mean 'density'"
  $<TARGET_FILE:solid_solver> ${bad}/unknown_key.yaml --out ${ASP_RUNS}/bad_unknown_key)
asperity_failure_test(solid_bad_negative_E 2 "negative_E.yaml:[0-9]+:[0-9]+: error: case.bodies\\[plate\\].material.E = -1e6 is out of range \\(must be > 0\\)"
  $<TARGET_FILE:solid_solver> ${bad}/negative_E.yaml --out ${ASP_RUNS}/bad_negative_E)
asperity_failure_test(solid_bad_nu_half 2 "nu_half.yaml:[0-9]+:[0-9]+: error: .*material.nu = 0.5 is out of range \\(must be > -1, < 0.5\\)"
  $<TARGET_FILE:solid_solver> ${bad}/nu_half.yaml --out ${ASP_RUNS}/bad_nu_half)
asperity_failure_test(solid_bad_missing_mesh 2 "missing_mesh.yaml:[0-9]+:[0-9]+: error: mesh file '.*no_such_mesh.msh' not found.*relative to the folder of the case"
  $<TARGET_FILE:solid_solver> ${bad}/missing_mesh.yaml --out ${ASP_RUNS}/bad_missing_mesh)
asperity_failure_test(solid_bad_nearly_incompressible_step 1 "after the watchdog line search, whose full steps raised the residual .*-fold, also with line_search: residual.*hint: neither line search .*element: fbar"
  $<TARGET_FILE:solid_solver> ${bad}/nearly_incompressible_press.yaml --out ${ASP_RUNS}/solid_bad_incompressible)
asperity_failure_test(solid_bad_inverted_element 1 "Newton did not converge in step 1.*element [0-9]+ is inverted \\(J = .*hint: .*reduce time.step"
  $<TARGET_FILE:solid_solver> ${bad}/inverted_element.yaml --out ${ASP_RUNS}/bad_inverted)
asperity_failure_test(solid_bad_boundary_name 2 "boundary_name.yaml:[0-9]+:[0-9]+: error: the mesh has no boundary named 'rigth'. did you mean 'right'"
  $<TARGET_FILE:solid_solver> ${bad}/boundary_name.yaml --out ${ASP_RUNS}/bad_boundary_name)
asperity_failure_test(solid_bad_bdf2_step_growth 2 "bdf2_step_growth.yaml:[0-9]+:[0-9]+: error: body 'plate': BDF2 is unstable when every step is more than 1 . sqrt.2. = 2.414 times the one before.*step_growth <= 2.4"
  $<TARGET_FILE:solid_solver> ${bad}/bdf2_step_growth.yaml --out ${ASP_RUNS}/bad_bdf2_step_growth)
asperity_failure_test(solid_bad_cli 2 "unknown option '--ot'. did you mean '--out'"
  $<TARGET_FILE:solid_solver> ${bad}/negative_E.yaml --ot x)
asperity_failure_test(solid_bad_inverted_initial_state 1 "the initial state is inverted: element [0-9]+ is inverted.*ramp them in with a curve"
  $<TARGET_FILE:solid_solver> ${bad}/inverted_initial_state.yaml --out ${ASP_RUNS}/bad_inverted_initial)
# A rotation left free (one corner held): the solve says the stiffness is singular and names the
# body (issue 25, item 6), instead of suggesting a smaller time step.
asperity_failure_test(solid_bad_rotation_free 1
  "hint: the residual grew .*-fold in one step: the stiffness is \\(nearly\\) singular, so a rigid motion is free .* hold body 'block'"
  $<TARGET_FILE:solid_solver> ${bad}/rotation_free.yaml --out ${ASP_RUNS}/solid_bad_rotation_free)
