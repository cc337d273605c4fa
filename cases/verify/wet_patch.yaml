# Wet patch test (issue 23): the drained patch of wet_patch_drained.yaml, now in a fluid. A flat
# block pressed by a solid stress sigma (its top is outside the fluid) onto a poroelastic
# roughness layer on a rigid foundation; the fluid around them carries the ambient pressure p_a
# (its side boundaries) to the block's sides and the layer's ends, where it enters the layer
# (fpi). Block and layer are confined laterally (rollers), so the exact state is uniform:
# contact stress sigma, and once drained, the pore pressure under the block equals p_a. Then the
# ambient pressure rises slowly past sigma (10 Pa/s): the block must lift off, everywhere at once,
# when the pore pressure under it passes sigma (lambda - f_n < 0 at every node).
# Five fields in four processes: fluid_solver, poro_solver, solid_solver, contact_broker.
name: wet_patch
description: block on a coated foundation in a fluid; contact stress, pore-pressure offset
parameters:
  sigma: 500
  p_a: 200
  rho: 1000
curves:
  load: {table: [[0, 0], [1, 1], [100, 1]]}
  ambient: {table: [[0, 0], [2, 0], [3, 1], [8, 1], [10, 2.25], [17, 2.6]]}  # times p_a: 450 Pa at 10 s, + 10 Pa/s
time: {mode: dynamic, end: 15.6, step: 0.1, theta: 1.0}
bodies:
  - name: fluid
    type: fluid
    grid: {origin: [-0.3, 0], size: [1.6, 0.3], cells: [32, 6]}
    fluid: {viscosity: 1.0, density: 1.0}
    time_scheme: backward_euler
    boundary_conditions:
      - {side: left, type: traction, components: normal, value: [p_a, 0], curve: ambient}
      - {side: right, type: traction, components: normal, value: [-p_a, 0], curve: ambient}  # [tx, ty] = -p n
      - {side: top, type: velocity, components: normal}
      - {side: bottom, type: velocity, components: normal}
  - name: layer
    type: poro
    mesh: {rectangle: {origin: [0, 0], size: [1, 0.1]}, cells: [5, 2]}
    material: {E: 1.0e4, nu: 0.0, kappa: 1.0e6, eta: 1.0, porosity: 0.5, permeability: 1.0e-4, density: rho}
    fluid: {viscosity: 1.0, density: 1.0}
    boundary_conditions:
      - {boundary: bottom, type: displacement, value: [0, 0]}
      - {boundary: left, type: displacement, components: x, value: [0]}
      - {boundary: right, type: displacement, components: x, value: [0]}
      - {boundary: bottom, type: fluid_velocity, components: normal, value: [0]}
  - name: block
    type: solid
    mesh: {rectangle: {origin: [0, 0.1], size: [1, 0.5]}, cells: [3, 2]}
    material: {E: 2.0e4, nu: 0.3, density: rho}
    boundary_conditions:
      - {boundary: top, type: traction, value: [0, -sigma], curve: load}
      - {boundary: left, type: displacement, components: x, value: [0]}
      - {boundary: right, type: displacement, components: x, value: [0]}
interfaces:
  - {name: wet_layer, type: fpi, between: [fluid.layer, layer.outline], alpha_bj: 1, beyond_box: true}
  - {name: wet_block, type: fsi, between: [fluid.block, block.outline], beyond_box: true}
  - {name: touch, type: contact, between: [layer.top, block.bottom]}
monitors:
  - {name: settlement, type: point, body: block, point: [0.5, 0.1], component: y, scale: -1}
  - {name: pore_pressure_top, type: point, body: layer, point: [0.5, 0.1], quantity: pressure}
  - {name: fluid_pressure_side, type: point, body: fluid, point: [-0.15, 0.2], quantity: pressure}
  - {name: fluid_force_block, type: force, body: fluid, boundary: block, component: y}
  - {name: block_momentum, type: momentum, body: block, component: y}
metrics:
  # Force balance of the block every window (issue 23, item 3): the applied load, the contact
  # force, the fluid's force and the inertial force (the rate of its momentum: backward Euler),
  # over the load; from the second window on (the monitors have no sample at t = 0 to take the
  # first window's rate from).
  - name: force_balance_max
    type: max_abs_expression
    of: "-sigma*load + touch_force + fluid_force_block - rate_block_momentum"
    reference: sigma
    from: 0.2
  # The drained steady state at p_a (t = 8).
  - {name: contact_pressure_spread, type: at_time, of: touch_pressure_spread, time: 8}
  - {name: contact_force, type: at_time, of: touch_force, time: 8}
  - {name: contact_stress_rel_err, type: relative_error, of: contact_force, reference: sigma}
  - {name: pore_offset, type: at_time, of: touch_pore_offset, time: 8}
  - {name: pore_offset_rel_err, type: relative_error, of: pore_offset, reference: p_a}
  - {name: effective_force, type: at_time, of: touch_effective_force, time: 8}
  - {name: effective_stress_rel_err, type: relative_error, of: effective_force, reference: sigma - p_a}
  # Lift-off: when the last node leaves the active set, and the ambient pressure then.
  - {name: liftoff_time, type: first_time, of: touch_active_nodes, below: 0.5, from: 10}
  - {name: first_release_time, type: first_time, of: touch_active_nodes, below: 5.5, from: 10}
  - {name: liftoff_pressure, type: expression, of: "p_a*(2.25 + 0.05*(liftoff_time - 10))"}
  - {name: liftoff_pressure_rel_err, type: relative_error, of: liftoff_pressure, reference: sigma}
  - {name: liftoff_spread_time, type: expression, of: liftoff_time - first_release_time}
coupling:
  participants: [fluid, layer, block, contact]
  scheme: multi
  controller: contact
  window: 0.1
  max_iterations: 150
  meshes:
    - {name: layer_outline, owner: layer, interface: wet_layer}
    - {name: block_outline, owner: block, interface: wet_block}
    - {name: layer_top, owner: layer, interface: touch}
    - {name: block_bottom, owner: block, interface: touch}
  data:
    - {name: layer_displacement, mesh: layer_outline, components: 2, from: layer, to: [fluid], quantity: displacement}
    - {name: layer_velocity, mesh: layer_outline, components: 2, from: layer, to: [fluid], quantity: velocity}
    - {name: layer_seepage, mesh: layer_outline, components: 2, from: layer, to: [fluid], quantity: seepage}
    - {name: layer_permeability, mesh: layer_outline, components: 1, from: layer, to: [fluid], quantity: permeability}
    - {name: layer_wet_force, mesh: layer_outline, components: 2, from: fluid, to: [layer], quantity: force}
    - {name: layer_fluid_force, mesh: layer_outline, components: 2, from: fluid, to: [layer], quantity: fluid_force}
    - {name: block_displacement, mesh: block_outline, components: 2, from: block, to: [fluid], quantity: displacement}
    - {name: block_velocity, mesh: block_outline, components: 2, from: block, to: [fluid], quantity: velocity}
    - {name: block_wet_force, mesh: block_outline, components: 2, from: fluid, to: [block], quantity: force}
    - {name: layer_position, mesh: layer_top, components: 2, from: layer, to: [contact], quantity: position}
    - {name: layer_pressure, mesh: layer_top, components: 1, from: layer, to: [contact], quantity: pressure}
    - {name: block_position, mesh: block_bottom, components: 2, from: block, to: [contact], quantity: position}
    - {name: lambda, mesh: layer_top, components: 1, from: contact, to: [contact], quantity: multiplier}
    - {name: layer_force, mesh: layer_top, components: 2, from: contact, to: [layer], quantity: force}
    - {name: layer_active, mesh: layer_top, components: 1, from: contact, to: [layer, fluid], quantity: active}
    - {name: block_force, mesh: block_bottom, components: 2, from: contact, to: [block], quantity: force}
  convergence:
    - {data: layer_position, absolute: 1.0e-10}
    - {data: block_position, absolute: 1.0e-10}
    - {data: layer_pressure, relative: 1.0e-7}
    - {data: lambda, relative: 1.0e-10, absolute: 1.0e-8}
    - {data: layer_fluid_force, relative: 1.0e-7}
    - {data: block_wet_force, relative: 1.0e-7}
  acceleration: {type: iqn-ils, initial_relaxation: 0.5, reuse: 4, filter: 1.0e-10}
participants:
  contact: {executable: contact_broker}
