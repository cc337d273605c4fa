# Fluid-poro interaction (issue 22): eq:w_fpi by Nitsche on a poro layer's outline cutting the
# fluid grid, the layer receiving the fluid's traction on its skeleton and the pressure condition
# on its fluid phase. Bounds are the acceptance criteria.
set(orch $<TARGET_FILE:orchestrator>)
set(check ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_run.py ${orch})

# 1. A manufactured coupled solution across an interface off the grid's lines, 8 ... 64 cells.
add_test(NAME fpi_manufactured_rates
  COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_fpi_mms.py ${orch} ${ASP_CASES}/verify/fpi_mms.yaml
          ${ASP_RUNS}/fpi_mms --cells 8,16,32,64 --min fluid_vel_l2=1.9 --min fluid_p_l2=1.4
          --min layer_d_l2=1.9 --min layer_v_l2=1.9 --min layer_p_l2=1.9)
# 2. Beavers and Joseph's channel over a porous bed: slip velocity and profile within 1 % of the
# closed form on the 32 x 48 grid (the interface between grid lines), with and without the
# seepage in the tangential condition (Saffman's simplification changes the slip by 6 %).
foreach(variant bj saffman)
  if(variant STREQUAL saffman)
    set(extra --set parameters.saffman=1 --set interfaces.0.saffman=true)
  else()
    set(extra)
  endif()
  add_test(NAME fpi_beavers_joseph_${variant}
    COMMAND ${check} ${ASP_CASES}/verify/fpi_beavers_joseph.yaml ${ASP_RUNS}/fpi_bj_${variant}
            --participants fluid,bed --set "bodies.fluid.grid.cells=[32,48]" --set "bodies.bed.mesh.cells=[32,8]" ${extra}
            --expect "summary['metrics']['slip_rel_error'] <= 0.01"
            --expect "summary['metrics']['q1_rel_error'] <= 0.01 and summary['metrics']['q2_rel_error'] <= 0.01"
            --expect "summary['metrics']['q3_rel_error'] <= 0.01"
            --expect "summary['metrics']['seepage_rel_error'] <= 0.01")
endforeach()
# 3. Flow through a porous plug between two reservoirs: the flux is Darcy's.
add_test(NAME fpi_porous_plug COMMAND ${check} ${ASP_CASES}/verify/fpi_plug.yaml ${ASP_RUNS}/fpi_plug
  --participants fluid,plug --expect "summary['metrics']['flux_rel_error'] <= 0.005"
  --expect "abs(summary['metrics']['p_left'] - 1) <= 0.005 and abs(summary['metrics']['p_right']) <= 0.005")
# A Robin weight on the layer's pore-pressure condition leaves the fixed point where it was (the
# two Robin parts cancel by mass balance): the plug's flux is still exact; 6 iterations instead of
# 3 at this beta (38 at 1e6: docs/wet-contact.md).
add_test(NAME fpi_porous_plug_robin COMMAND ${check} ${ASP_CASES}/verify/fpi_plug.yaml ${ASP_RUNS}/fpi_plug_robin
  --participants fluid,plug --set interfaces.faces.robin_resistance=1e4
  --expect "summary['metrics']['flux_rel_error'] <= 1e-8"
  --expect "abs(summary['metrics']['p_left'] - 1) <= 0.005 and abs(summary['metrics']['p_right']) <= 0.005")
# Bad input: an fpi interface against a solid, a Beavers-Joseph constant <= 0, a layer the fluid
# never meets.
asperity_failure_test(fpi_bad_against_solid 2 "against_solid.yaml:[0-9]+:[0-9]+: error: interface 'faces' is of type fpi, which couples the fluid with a poro layer. 'plug' is a solid body"
  ${orch} validate ${ASP_CASES}/bad/fpi/against_solid.yaml)
asperity_failure_test(fpi_bad_alpha_bj 2 "alpha_bj_zero.yaml:[0-9]+:[0-9]+: error: case.interfaces\\[faces\\].alpha_bj = 0 is out of range \\(must be > 0\\)"
  ${orch} validate ${ASP_CASES}/bad/fpi/alpha_bj_zero.yaml)
asperity_failure_test(fpi_bad_outside_grid 2 "outside_grid.yaml:[0-9]+:[0-9]+: error: interface 'faces': boundary 'outline' of 'plug' .* lies outside the fluid's grid .* the fluid never meets it"
  ${orch} validate ${ASP_CASES}/bad/fpi/outside_grid.yaml)
# 4. Partitioned iterations over the permeability: the plug for K = 1e-6 ... 1e-12 m^2 with
# constant relaxation, Aitken and IQN-ILS; each run converges (no stall: < 30 iterations) to
# Darcy's flux within 0.5 % (bench/fpi_permeability_sweep.sh runs every decade).
add_test(NAME fpi_permeability_sweep
  COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_fpi_permeability_sweep.py ${orch} ${ASP_CASES}/verify/fpi_plug.yaml
          ${ASP_RUNS}/fpi_permeability_sweep --k 1e-6,1e-9,1e-12 --max-iterations 30 --max-error 0.005)

# The paper's leakage test, coarse (fluid 51 x 20, S1 50 x 10, S2 100 x 2; the layer as in the case;
# the first two levels, 57 s): the stationary leak of the coupled four-participant scene against
# the 1D reduction of the squeezed layer (within 5 %: the reduction ignores the entrance zones at
# both ends of the squeezed part, about 2 delta / L = 4 %; measured -4.1 % and -0.7 %) and against
# the layer alone with the same loads (within 2 %; measured -1.5 % and +0.3 %, on the case's grids
# -0.9 % and +0.4 %), the reservoirs' pressure drop below 1 % of p_in, the plots.
set(leak_levels --set time.end=7 --set "metrics.stationary_leak.times=[6,7]" --set "metrics.stress_levels_kPa.times=[6,7]")
add_test(NAME leakage_coarse
  COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_leakage.py ${orch} ${ASP_CASES}/paper/leakage.yaml
          ${ASP_CASES}/paper/leakage_layer_alone.yaml ${ASP_RUNS}/leakage_coarse --levels 2
          --max-1d-error 0.05 --max-alone-diff 0.02 ${leak_levels}
          --set "bodies.fluid.grid.cells=[51,20]" --set "bodies.s1.mesh.cells=[50,10]" --set "bodies.s2.mesh.cells=[100,2]"
          --set "plots.layer_fields.times=[6,7]"
          --set-alone time.end=7 --set-alone "metrics.stationary_leak.times=[6,7]"
          --set-alone "metrics.stress_levels_kPa.times=[6,7]" --set-alone "bodies.layer.reference.times=[6,7]")
set_tests_properties(leakage_coarse PROPERTIES TIMEOUT 900)
# A restart in the middle of a level change (t = 6 s, coarse) continues as the straight run does:
# the fluid's and the layer's data on the other participants' meshes start from the controller's
# saved values (before: from zero, and the restarted window failed).
add_test(NAME leakage_restart_equals_straight_run
  COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_restart_equal.py ${orch} ${ASP_CASES}/paper/leakage.yaml
          ${ASP_RUNS}/leakage_restart --t1 6 --t2 6.3 --participants fluid,s1,layer,s2 --monitor layer:leak_rate
          --rtol 1e-5 --set "bodies.fluid.grid.cells=[51,20]" --set "bodies.s1.mesh.cells=[50,10]"
          --set "bodies.s2.mesh.cells=[100,2]" --set "metrics.stationary_leak.times=[6]"
          --set "metrics.stress_levels_kPa.times=[6]" --set "plots.layer_fields.times=[6]")
set_tests_properties(leakage_restart_equals_straight_run PROPERTIES TIMEOUT 900)
# 4b. Partitioned = monolithic: the in-process Newton over the fluid and the layer together
# (verification/fpi_monolithic, its Jacobian checked against differences of both residuals) and
# the partitioned runs with constant relaxation (0.25: 0.5 diverges at K = 1e-3, docs/fpi.md),
# Aitken and IQN-ILS at two coupling tolerances, on Beavers and Joseph's channel for K = 1e-3
# and 1e-9: every monitor within 10 x the tolerance of the monolithic value.
add_test(NAME fpi_partitioned_equals_monolithic
  COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_fpi_monolithic.py ${orch} $<TARGET_FILE:fpi_monolithic>
          ${ASP_CASES}/verify/fpi_beavers_joseph.yaml ${ASP_RUNS}/fpi_monolithic --k 1e-3,1e-9
          --accelerations constant:0.25,aitken,iqn-ils --tolerances 1e-5,1e-8 --factor 10 --max-iterations 80)
asperity_failure_test(fpi_monolithic_refuses_a_moving_layer 2
  "the layer's fpi boundary moved by .* keeps the cut geometry fixed \\(hold the layer's skeleton\\)"
  $<TARGET_FILE:fpi_monolithic> ${ASP_CASES}/verify/fpi_mms.yaml --out ${ASP_RUNS}/fpi_monolithic_mms)
