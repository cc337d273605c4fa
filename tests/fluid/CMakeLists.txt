# Verification of the CutFEM fluid solver (issue 4). Bounds are the acceptance criteria; every
# run goes through the orchestrator so that the run directory (plots included) is checked too.
set(orch $<TARGET_FILE:orchestrator>)
set(check ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_run.py ${orch})
add_test(NAME fluid_mms_fitted COMMAND ${check} ${ASP_CASES}/verify/fluid_mms_fitted.yaml ${ASP_RUNS}/fluid_mms_fitted
  --participants fluid_solver --plots convergence.png
  --expect "summary['metrics']['vel_l2_rate'] >= 1.9" --expect "summary['metrics']['vel_h1_rate'] >= 0.95"
  --expect "summary['metrics']['p_l2_rate'] >= 1.4")
# A tilted cut channel whose walls meet the traction outlet (issue 21): pressure rate 1.89 (0.60
# before the outlet's traction was integrated over the fluid part of its cut cells only).
add_test(NAME fluid_mms_tilted COMMAND ${check} ${ASP_CASES}/verify/fluid_mms_tilted.yaml ${ASP_RUNS}/fluid_mms_tilted
  --participants fluid_solver --plots convergence.png
  --expect "summary['metrics']['vel_l2_rate'] >= 1.9" --expect "summary['metrics']['vel_h1_rate'] >= 0.95"
  --expect "summary['metrics']['p_l2_rate'] >= 1.4 and summary['metrics']['p_l2_rate_64'] >= 1.4")
add_test(NAME fluid_mms_cut COMMAND ${check} ${ASP_CASES}/verify/fluid_mms_cut.yaml ${ASP_RUNS}/fluid_mms_cut
  --participants fluid_solver --plots convergence.png
  --expect "summary['metrics']['vel_l2_rate'] >= 1.9" --expect "summary['metrics']['vel_h1_rate'] >= 0.95"
  --expect "summary['metrics']['p_l2_rate'] >= 1.4"
  --expect "summary['metrics']['shift9_smallest_cut_fraction'] <= 1.1e-8"
  --expect "summary['metrics']['cut_error_spread'] < 2"
  --expect "summary['metrics']['cond_spread'] < 10")
add_test(NAME fluid_schaefer_turek_2d1 COMMAND ${check} ${ASP_CASES}/verify/schaefer_turek_2d1.yaml
  ${ASP_RUNS}/fluid_schaefer_turek_2d1 --participants fluid_solver
  --expect "summary['metrics']['drag_rel_error'] <= 0.005"
  --expect "summary['metrics']['lift_rel_error'] <= 0.05"
  --expect "summary['metrics']['dp_rel_error'] <= 0.005")
# Water at rest under a gradient body force (issue 21, item 2): steady Newton fails without
# grad-div, converges with it (spurious velocity rate >= 1.9, cut cells within 2x of uncut ones);
# transient converges with and without it (docs/fluid.md, "Water-like fluids").
add_test(NAME fluid_gradient_force_water COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_gradient_force.py ${orch}
  ${ASP_CASES}/verify/fluid_gradient_force.yaml ${ASP_RUNS}/fluid_gradient_force_water)
# The Nitsche penalty must not decide where the fluid sees a body (issue 21, item 1): CFD1's flag
# translated by 0.13 h, its lift over 1/gamma = 3, 10, 100 within 2 % with the mean penalty (the
# default), above 10 % apart with the pointwise one (docs/fluid.md, "Penalty locking").
add_test(NAME fluid_nitsche_penalty_locking COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_nitsche_penalty.py $<TARGET_FILE:fluid_solver>
  ${ASP_CASES}/verify/turek_hron_cfd1.yaml ${ASP_RUNS}/fluid_nitsche_penalty_locking)
# Schaefer-Turek 2D-1's dp on shifted grids at D/h = 32: within 0.3 % at 1/gamma = 30 (the
# stagnation points need the penalty; at 10 dp is up to 0.9 % low), docs/fluid.md.
add_test(NAME fluid_schaefer_turek_2d1_shifted_dp COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_shifted_dp.py
  $<TARGET_FILE:fluid_solver> ${ASP_CASES}/verify/schaefer_turek_2d1.yaml ${ASP_RUNS}/fluid_schaefer_turek_2d1_shifted_dp)
# Turek-Hron CFD1 (rigid flag, Re = 20), h = 0.003125 near the body: measured drag 14.2935
# (0.02 %), lift 1.1201 (0.10 %). Over grid shifts across the flag the lift moves within
# 1.114-1.126 (docs/fsi.md, bench/fsi/cut_sensitivity.py): bounds drag 0.5 %, lift 1 %.
add_test(NAME fluid_turek_hron_cfd1 COMMAND ${check} ${ASP_CASES}/verify/turek_hron_cfd1.yaml
  ${ASP_RUNS}/fluid_turek_hron_cfd1 --participants fluid_solver
  --expect "summary['metrics']['drag_rel_error'] <= 0.005"
  --expect "summary['metrics']['lift_rel_error'] <= 0.01")
# A body edge sliding off a grid line (sliver cells behind half the flag's tip) must not make
# the lift jump: cell aggregation keeps it below 0.5 % (measured 0.23 %; 1.65 % without).
add_test(NAME fluid_sliver_force_jump COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_sliver_jump.py
  $<TARGET_FILE:fluid_solver> ${ASP_CASES}/verify/turek_hron_cfd1.yaml ${ASP_RUNS}/fluid_sliver_force_jump)

# Bad input: a clear message (file and line for case problems) and a non-zero exit.
set(bad ${ASP_CASES}/bad/fluid)
set(fluid $<TARGET_FILE:fluid_solver>)
asperity_failure_test(fluid_bad_body_outside 2 "body_outside.yaml:[0-9]+:[0-9]+: error: body 'cylinder' leaves the fluid box.*enlarge the box, move the body, or set beyond_box: true on it"
  ${fluid} ${bad}/body_outside.yaml --out ${ASP_RUNS}/fluid_bad_body_outside)
asperity_failure_test(fluid_bad_self_intersecting 2 "self_intersecting.yaml:[0-9]+:[0-9]+: error: body 'bowtie': its boundary crosses itself"
  ${fluid} ${bad}/self_intersecting.yaml --out ${ASP_RUNS}/fluid_bad_self_intersecting)
asperity_failure_test(fluid_bad_zero_viscosity 2 "zero_viscosity.yaml:[0-9]+:[0-9]+: error: .*fluid.viscosity = 0 is out of range \\(must be > 0\\)"
  ${fluid} ${bad}/zero_viscosity.yaml --out ${ASP_RUNS}/fluid_bad_zero_viscosity)
asperity_failure_test(fluid_bad_too_fast 1 "embedded body 'plate' moves 0.05 m in the step from t = 0 to 0.1, more than one cell.*reduce time.step below 0.05 s"
  ${fluid} ${bad}/too_fast.yaml --out ${ASP_RUNS}/fluid_bad_too_fast)
# A steady water-like fluid whose Newton fails names grad-div (issue 21, item 2).
asperity_failure_test(fluid_steady_water_hint_names_grad_div 1 "rho/mu = 1e.06: for a water-like fluid at rest or slow, set stabilisation.grad_div"
  ${fluid} ${ASP_CASES}/verify/fluid_gradient_force.yaml --out ${ASP_RUNS}/fluid_steady_water_hint --set parameters.nu_gd=0)
asperity_failure_test(fluid_bad_not_solenoidal 2 "not_solenoidal.yaml:[0-9]+:[0-9]+: error: the manufactured velocity is not divergence-free.*stream function"
  ${fluid} ${bad}/not_solenoidal.yaml --out ${ASP_RUNS}/fluid_bad_not_solenoidal)
asperity_failure_test(fluid_bad_segments 2 "segments_short.yaml:[0-9]+:[0-9]+: error: the x segments end at 0.9.*make the last segment's 'to' the box edge"
  ${fluid} ${bad}/segments_short.yaml --out ${ASP_RUNS}/fluid_bad_segments)
asperity_failure_test(fluid_bad_unknown_embedded 2 "unknown_embedded.yaml:[0-9]+:[0-9]+: error: no embedded body 'cylindre'. did you mean 'cylinder'"
  ${fluid} ${bad}/unknown_embedded.yaml --out ${ASP_RUNS}/fluid_bad_unknown_embedded)
# Squeeze film: the lubrication limit, the O(h/L) end correction halving with h, and the gap
# closing (the film becomes an island, is dropped, the run reaches its end).
add_test(NAME fluid_squeeze_film COMMAND ${check} ${ASP_CASES}/verify/squeeze_film.yaml ${ASP_RUNS}/fluid_squeeze_film
  --participants fluid_solver --plots force.png
  --expect "summary['metrics']['lubrication_limit_error'] <= 0.05"
  --expect "0.4 <= summary['metrics']['squeeze_force_error_h0025'] / summary['metrics']['squeeze_force_error_h005'] <= 0.7"
  --expect "summary['metrics']['reached_contact'] == 1"
  --expect "summary['metrics']['dropped_islands'] == 1")
# A moving body: cells switch between outside, cut and fluid, nodes are exposed; the force
# history stays smooth (largest second difference below 5 % of the force range).
add_test(NAME fluid_oscillating_cylinder COMMAND ${check} ${ASP_CASES}/verify/oscillating_cylinder.yaml
  ${ASP_RUNS}/fluid_oscillating_cylinder --participants fluid_solver --plots drag.png
  --expect "summary['metrics']['exposed_nodes'] > 0"
  --expect "summary['metrics']['force_roughness'] <= 0.05"
  --expect "summary['metrics']['drag_amplitude'] > 0.1")
# The consistent nodal forces on the cylinder's vertices (the coupling data) add up to the drag.
set_tests_properties(fluid_schaefer_turek_2d1 PROPERTIES FIXTURES_SETUP st2d1)
add_test(NAME fluid_nodal_forces_sum_to_drag COMMAND ${ASPERITY_PYTHON} -c
  "import csv,json,sys; d='${ASP_RUNS}/fluid_schaefer_turek_2d1'; m=json.load(open(d+'/summary.json'))['metrics']; rows=list(csv.DictReader(open(d+'/results/cylinder_nodal_forces.csv'))); fx=sum(float(r['fx']) for r in rows)*2/(0.2**2*0.1); fy=sum(float(r['fy']) for r in rows)*2/(0.2**2*0.1); print('vertices', len(rows), 'sum fx', fx, 'drag', m['drag'], 'sum fy', fy, 'lift', m['lift']); sys.exit(0 if len(rows) == 512 and abs(fx-m['drag']) < 1e-9*abs(m['drag']) and abs(fy-m['lift']) < 1e-7 else 1)")
set_tests_properties(fluid_nodal_forces_sum_to_drag PROPERTIES FIXTURES_REQUIRED st2d1)
asperity_failure_test(fluid_bad_steady_newton 1 "fluid 'fluid': Newton did not converge in step 1.*hint: Newton found no way from its start to this steady flow: reach it in smaller load steps"
  ${fluid} ${bad}/steady_newton_fails.yaml --out ${ASP_RUNS}/fluid_bad_steady_newton)
asperity_failure_test(fluid_bad_components 2 "components_on_traction.yaml:[0-9]+:[0-9]+: error: 'components: tangential' applies to velocity sides"
  ${fluid} ${bad}/components_on_traction.yaml --out ${ASP_RUNS}/fluid_bad_components)

# Partitioned FSI groundwork (issue 7): fluid_solver and solid_solver as two processes, the
# fluid cut by the block's outline; a very stiff block must give the rigid block's forces.
add_test(NAME fluid_fsi_rigid_block COMMAND ${check} ${ASP_CASES}/coupling/fsi_rigid_block.yaml
  ${ASP_RUNS}/fluid_fsi_rigid_block --participants fluid_solver)
set_tests_properties(fluid_fsi_rigid_block PROPERTIES FIXTURES_SETUP fsi_rigid)
add_test(NAME fluid_fsi_stiff_block COMMAND ${check} ${ASP_CASES}/coupling/fsi_stiff_block.yaml
  ${ASP_RUNS}/fluid_fsi_stiff_block --participants fluid,block
  --expect "summary['coupling']['converged_windows'] == 2"
  --expect "summary['coupling']['iterations_mean'] <= 4"
  --expect "set(summary['coupling']['solve_s']) == {'fluid', 'block'}"
  --expect "summary['coupling']['wall_s'] >= sum(summary['coupling']['solve_s'].values()) > 0"
  --expect "0 <= summary['coupling']['overhead_s'] < summary['coupling']['wall_s']")
set_tests_properties(fluid_fsi_stiff_block PROPERTIES FIXTURES_SETUP fsi_stiff)
add_test(NAME fluid_fsi_stiff_equals_rigid COMMAND ${ASPERITY_PYTHON} -c
  "import json,sys; a=json.load(open('${ASP_RUNS}/fluid_fsi_stiff_block/summary.json'))['metrics']; b=json.load(open('${ASP_RUNS}/fluid_fsi_rigid_block/summary.json'))['metrics']; dx=abs(a['fluid_block_fx']/b['block_fx']-1); dy=abs(a['fluid_block_fy']-b['block_fy'])/abs(b['block_fx']); print('coupled', a['fluid_block_fx'], a['fluid_block_fy'], 'rigid', b['block_fx'], b['block_fy'], 'relative', dx, dy); sys.exit(0 if dx < 1e-5 and dy < 1e-5 else 1)")
set_tests_properties(fluid_fsi_stiff_equals_rigid PROPERTIES FIXTURES_REQUIRED "fsi_rigid;fsi_stiff")

# Turek-Hron FSI1, the case as shipped: fluid D/h = 16 around the cylinder (28k unknowns), flag
# 280 x 16 SVK cells, one steady window, IQN-ILS to 1e-6. Measured: ux_A 2.2496e-5 (0.9 %),
# uy_A 8.002e-4 (2.5 %), drag 14.333 (0.3 %), lift 0.7651 (0.2 %), 9 iterations, overhead 0.1 %.
# Bounds on this grid: ux_A 3 %, uy_A 6 % (over grid shifts and penalties uy_A spans -5.9 ... +17.5 %
# on this grid, docs/fsi.md), drag 2 %, lift 5 %.
add_test(NAME fsi_turek_hron_fsi1_coarse COMMAND ${check} ${ASP_CASES}/verify/turek_hron_fsi1.yaml
  ${ASP_RUNS}/fsi_turek_hron_fsi1 --participants fluid,flag
  --plots flag_iterations.png,fluid_iterations.png,coupling_residuals.png,coupling_time.png
  --expect "summary['coupling']['converged_windows'] == 1"
  --expect "summary['metrics']['ux_A_rel_error'] <= 0.03"
  --expect "summary['metrics']['uy_A_rel_error'] <= 0.06"
  --expect "summary['metrics']['drag_rel_error'] <= 0.02"
  --expect "summary['metrics']['lift_rel_error'] <= 0.05"
  --expect "summary['coupling']['overhead_share'] < 0.05")
# The same scene parallel-implicit (both data sets accelerated) reaches the same fixed point.
add_test(NAME fsi_fsi1_parallel_implicit COMMAND ${check} ${ASP_CASES}/verify/turek_hron_fsi1.yaml
  ${ASP_RUNS}/fsi_fsi1_parallel --participants fluid,flag --set parameters.r=0.5 --set coupling.scheme=parallel-implicit
  --expect "summary['coupling']['scheme'] == 'parallel-implicit'"
  --expect "abs(summary['metrics']['uy_A'] / 9.3766758e-4 - 1) < 1e-4"
  --expect "abs(summary['metrics']['drag'] / 14.7700006 - 1) < 1e-5")
# ... and with Aitken relaxation instead of IQN-ILS (selectable in the case).
add_test(NAME fsi_fsi1_aitken COMMAND ${check} ${ASP_CASES}/verify/turek_hron_fsi1.yaml
  ${ASP_RUNS}/fsi_fsi1_aitken --participants fluid,flag --set parameters.r=0.5
  --set coupling.acceleration.type=aitken
  --expect "abs(summary['metrics']['uy_A'] / 9.3766758e-4 - 1) < 1e-4"
  --expect "abs(summary['metrics']['drag'] / 14.7700006 - 1) < 1e-5")
# Tightening the coupling tolerance 1e-4 ... 1e-10 moves the answer less and less (half grid).
add_test(NAME fsi_fsi1_tolerance_table COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_tolerance_table.py ${orch}
  ${ASP_CASES}/verify/turek_hron_fsi1.yaml ${ASP_RUNS}/fsi_fsi1_tolerance --metrics ux_A,uy_A,drag,lift
  --set parameters.r=0.5)
# Turek-Hron FSI3 start-up (rho_s / rho_f = 1, the added-mass stress test) on the half grid
# (7k fluid unknowns, flag 140 x 8, aggregation and the faded ghost penalty of the case), dt = 0.01,
# the first 0.5 s: IQN-ILS converges every window to 1e-6 with at most 10 iterations on average
# (measured 3.98 with the flag on BDF2, 4.56 on the trapezoidal rule; Aitken and constant:
# docs/fsi.md). A coupling iteration here takes ~45 ms, of which the coupling's exchange and
# IQN-ILS ~1.9 ms (mostly thread wake-ups under load: 4-6 % of the wall, so the share is asserted
# on FSI1, 0.3 %); here its absolute size per iteration.
add_test(NAME fsi_turek_hron_fsi3_startup COMMAND ${check} ${ASP_CASES}/verify/turek_hron_fsi3.yaml
  ${ASP_RUNS}/fsi_turek_hron_fsi3 --participants fluid,flag
  --set parameters.r=0.5 --set parameters.dt=0.01 --plots flag_uy_A.png,coupling_time.png
  --expect "summary['coupling']['converged_windows'] == 50"
  --expect "summary['coupling']['iterations_mean'] <= 10"
  --expect "summary['coupling']['overhead_s'] / summary['coupling']['iterations_total'] < 0.01")
asperity_failure_test(fluid_bad_standalone_fsi 2 "fsi_stiff_block.yaml:[0-9]+:[0-9]+: error: embedded body 'block' is the wetted boundary of a solid \\(fsi interface\\): the scene is coupled.*orchestrator run"
  ${fluid} ${ASP_CASES}/coupling/fsi_stiff_block.yaml --out ${ASP_RUNS}/fluid_bad_standalone_fsi)
# A participant name that is no body of the solver's kind is refused with the bodies there are.
asperity_failure_test(coupled_bad_participant_name 1 "no solid body named 'blok'.*did you mean 'block'\\? \\(the case's solid bodies: block\\)"
  $<TARGET_FILE:solid_solver> ${ASP_CASES}/coupling/fsi_stiff_block.yaml --participant blok)
asperity_failure_test(coupled_bad_fluid_participant_name 1 "no fluid body named 'blok' \\(the case's fluid bodies: fluid\\)"
  ${fluid} ${ASP_CASES}/coupling/fsi_stiff_block.yaml --participant blok)
# Restart files (`orchestrator run --restart-from`): the FSI3 start-up (half grid, dt = 0.01) to
# t = 0.06 and on to 0.12 agrees with the straight run to the coupling tolerance (measured 5e-7 of
# uy_A's largest value); restarted on the twice finer fluid grid, the cylinder's drag in the first
# window is that grid's (measured 0.57 % off its straight run; the old grid's 3.3 %); restarted on
# a twice finer flag, uy_A at t = 0.12 is nearer that flag's straight run than the old flag's is
# (by less than half); the errors of a bad --restart-from.
add_test(NAME fsi_restart COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_restart.py ${orch}
  ${ASP_CASES}/verify/turek_hron_fsi3.yaml ${ASP_RUNS}/fsi_restart --set parameters.r=0.5 --set parameters.dt=0.01
  --t1 0.06 --t2 0.12 --monitor uy_A --regrid parameters.r=1 --regrid "bodies.flag.mesh.cells=[140, 8]"
  --solid-regrid "bodies.flag.mesh.cells=[280, 16]")
# The case's flag is on BDF2 (its step before goes through the restart states above); the same
# restart with the flag on the trapezoidal rule (time_scheme: theta) agrees with its straight run too.
add_test(NAME fsi_restart_theta COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_restart.py ${orch}
  ${ASP_CASES}/verify/turek_hron_fsi3.yaml ${ASP_RUNS}/fsi_restart_theta --set parameters.r=0.5 --set parameters.dt=0.01
  --set bodies.flag.time_scheme=theta --t1 0.06 --t2 0.12 --monitor uy_A)
# Out of memory is said as such, with what to do, and the run directory keeps its summary (issue
# 25, item 1): the fluid under a 600 MB address-space limit.
asperity_failure_test(fluid_out_of_memory 4 "out of memory .* use a coarser mesh or grid"
  sh -c "ulimit -v 600000 && exec $<TARGET_FILE:fluid_solver> ${ASP_CASES}/verify/fluid_mms_fitted.yaml --out ${ASP_RUNS}/fluid_oom --quiet --set 'study.refinement.cells=[[600,600],[1200,1200]]'")
