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
# Bad input: an fpi interface against a solid, a Beavers-Joseph constant <= 0, a layer the fluid
# never meets.
asperity_failure_test(fpi_bad_against_solid 2 "against_solid.yaml:[0-9]+:[0-9]+: error: interface 'faces' is of type fpi, which couples the fluid with a poro layer. 'plug' is a solid body"
  ${orch} validate ${ASP_CASES}/bad/fpi/against_solid.yaml)
asperity_failure_test(fpi_bad_alpha_bj 2 "alpha_bj_zero.yaml:[0-9]+:[0-9]+: error: case.interfaces\\[faces\\].alpha_bj = 0 is out of range \\(must be > 0\\)"
  ${orch} validate ${ASP_CASES}/bad/fpi/alpha_bj_zero.yaml)
asperity_failure_test(fpi_bad_outside_grid 2 "outside_grid.yaml:[0-9]+:[0-9]+: error: interface 'faces': boundary 'outline' of 'plug' .* lies outside the fluid's grid .* the fluid never meets it"
  ${orch} validate ${ASP_CASES}/bad/fpi/outside_grid.yaml)
