# Wet contact (issue 23): contact through the poroelastic roughness layer, the pore-pressure
# offset of eq:w_KKT and the no-outflow terms of eq:w_contact_f on the broker's active set.
set(orch $<TARGET_FILE:orchestrator>)
set(check ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_run.py ${orch})
# Steady state of the drained patch: uniform contact stress sigma, pore-pressure offset p_a (the
# contact zone is impermeable: without the broker's flags the offset is 1.5 instead of 200).
add_test(NAME wet_patch_drained COMMAND ${check} ${ASP_CASES}/verify/wet_patch_drained.yaml ${ASP_RUNS}/wet_patch_drained
  --participants layer,block,contact
  --expect "summary['metrics']['force_balance_max'] <= 1e-6"
  --expect "summary['metrics']['contact_pressure_spread'] <= 1e-6"
  --expect "summary['metrics']['contact_stress_rel_err'] <= 1e-6"
  --expect "summary['metrics']['pore_offset_rel_err'] <= 1e-6"
  --expect "summary['metrics']['effective_stress_rel_err'] <= 1e-6"
  --expect "abs(summary['metrics']['pore_offset_before_ambient']) <= 1e-3 * 500")
# The same patch in a fluid: the ambient pressure comes from the fluid's traction sides through
# fpi into the layer's ends; the closed zone is closed for the fluid (contact_closure.hpp). The
# errors scale with the closure's end overlap (1e-6 of a cell): 1.6e-7 spread, 3e-8 stress.
# Then the ambient pressure rises past sigma at 10 Pa/s: lift-off at 500.9 Pa (0.18 %), every
# node in the same window.
add_test(NAME wet_patch_in_fluid COMMAND ${check} ${ASP_CASES}/verify/wet_patch.yaml ${ASP_RUNS}/wet_patch
  --participants fluid,layer,block,contact
  --expect "summary['metrics']['force_balance_max'] <= 1e-6"
  --expect "summary['metrics']['contact_pressure_spread'] <= 1e-6"
  --expect "summary['metrics']['contact_stress_rel_err'] <= 1e-6"
  --expect "summary['metrics']['pore_offset_rel_err'] <= 1e-6"
  --expect "summary['metrics']['effective_stress_rel_err'] <= 1e-6"
  --expect "summary['metrics']['liftoff_pressure_rel_err'] <= 0.01"
  --expect "summary['metrics']['liftoff_spread_time'] < 0.1")
# The no-collision paradox on a smooth wall: a block pushed by a constant force through a viscous
# film. The rate of 1/(2 h^2) over F/(mu L^3), measured over two intervals and extrapolated to
# h -> 0, is the lubrication limit 1 (1.043 on this grid, 1.014 on the twice finer one); the gap
# falls as t^(-1/2) and stays open (0.0366 at t = 4 from 0.1).
add_test(NAME wet_no_collision_smooth_wall COMMAND ${check} ${ASP_CASES}/verify/no_collision_smooth.yaml
  ${ASP_RUNS}/no_collision_smooth --participants fluid,block
  --expect "summary['metrics']['lubrication_limit_error'] <= 0.05"
  --expect "summary['metrics']['k_early'] < summary['metrics']['k_late'] < 1"
  --expect "summary['metrics']['gap_end'] > 0")
# Partitioned = monolithic (verification 4): the drained patch (layer, block, broker) against the
# in-process Newton over the layer, the block and the multipliers with the pore-pressure offset
# and the closed facets, stepped to the partitioned run's window ends (its cut-backs alike).
# Both partitioned paths: the case as shipped (the broker's interface Newton: 4.0e-9, 6.5e-9,
# 2.7e-9) and IQN-ILS on all data (the compliances removed: 7.6e-9, 1.4e-8, 2.7e-9).
add_test(NAME wet_partitioned_equals_monolithic
  COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_contact_monolithic.py ${orch} $<TARGET_FILE:contact_monolithic>
          ${ASP_CASES}/verify/wet_patch_drained.yaml ${ASP_RUNS}/wet_monolithic --max-diff 1e-6)
add_test(NAME wet_partitioned_iqn_equals_monolithic
  COMMAND ${ASPERITY_PYTHON} ${ASP_TOOLS}/check_contact_monolithic.py ${orch} $<TARGET_FILE:contact_monolithic>
          ${ASP_CASES}/verify/wet_patch_drained.yaml ${ASP_RUNS}/wet_monolithic_iqn --max-diff 1e-6
          --set "coupling.acceleration={type: iqn-ils, initial_relaxation: 0.5, reuse: 4, filter: 1.0e-10}"
          --set "coupling.data=[{name: layer_position, mesh: layer_top, components: 2, from: layer, to: [contact], quantity: position}, {name: layer_pressure, mesh: layer_top, components: 1, from: layer, to: [contact], quantity: pressure}, {name: block_position, mesh: block_bottom, components: 2, from: block, to: [contact], quantity: position}, {name: lambda, mesh: layer_top, components: 1, from: contact, to: [contact], quantity: multiplier}, {name: layer_force, mesh: layer_top, components: 2, from: contact, to: [layer], quantity: force}, {name: layer_active, mesh: layer_top, components: 1, from: contact, to: [layer], quantity: active}, {name: block_force, mesh: block_bottom, components: 2, from: contact, to: [block], quantity: force}]")
# The monolithic Jacobian (both bodies' tangents, the multipliers' force columns, the gap and
# pore-offset rows, the layer's scaling) against central differences: 5e-9 measured.
add_test(NAME wet_monolithic_jacobian_matches_finite_differences
  COMMAND $<TARGET_FILE:contact_monolithic> ${ASP_CASES}/verify/wet_patch_drained.yaml
          --out ${ASP_RUNS}/wet_monolithic_jacobian --check-jacobian 1e-6 --set time.end=0.1)
