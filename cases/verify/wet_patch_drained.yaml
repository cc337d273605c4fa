# Wet patch test, first stage (issue 23): a flat block pressed by a solid stress sigma onto a
# poroelastic roughness layer on a rigid foundation, the ambient fluid pressure p_a acting as
# boundary data (no fluid participant: the layer's ends are drained to p_a). Block and layer have
# the same width and both are confined laterally (rollers on their sides, which also carry the
# ambient pressure on the block's sides), so the exact state is uniform: contact stress lambda = sigma everywhere, and once the layer has drained the
# pore pressure under the block equals p_a, so the pore-pressure offset of eq:w_KKT is f_n = p_a
# and the effective contact stress lambda - f_n = sigma - p_a. The contact zone is impermeable
# (eq:w_contact_f on the segments the broker reports active): without it the layer would drain
# through its top to p = 0. Dynamic (backward Euler): the block is held only by the contact.
name: wet_patch_drained
description: block on a drained poro layer, pore-pressure offset and no-outflow from the broker
parameters:
  sigma: 500
  p_a: 200
  rho: 1000
curves:
  load: {table: [[0, 0], [1, 1], [10, 1]]}
  ambient: {table: [[0, 0], [2, 0], [3, 1], [10, 1]]}
time: {mode: dynamic, end: 6.0, step: 0.1, theta: 1.0}
bodies:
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
      - {boundary: left, type: fluid_pressure, value: [p_a], curve: ambient}
      - {boundary: right, type: fluid_pressure, value: [p_a], curve: ambient}
  - name: block
    type: solid
    mesh: {rectangle: {origin: [0, 0.1], size: [1, 0.5]}, cells: [3, 2]}
    material: {E: 2.0e4, nu: 0.3, density: rho}
    boundary_conditions:
      - {boundary: top, type: traction, value: [0, -sigma], curve: load}
      - {boundary: left, type: displacement, components: x, value: [0]}
      - {boundary: right, type: displacement, components: x, value: [0]}
interfaces:
  - {name: touch, type: contact, between: [layer.top, block.bottom]}
monitors:
  - {name: settlement, type: point, body: block, point: [0.5, 0.1], component: y, scale: -1}
  - {name: pore_pressure_top, type: point, body: layer, point: [0.5, 0.1], quantity: pressure}
  - {name: block_momentum, type: momentum, body: block, component: y}
metrics:
  # Force balance of the block every window from the second on (docs/wet-contact.md): applied
  # load, contact force and inertial force, over the load.
  - name: force_balance_max
    type: max_abs_expression
    of: "-sigma*load + touch_force - rate_block_momentum"
    reference: sigma
    from: 0.2
  # The steady state at the end: uniform contact stress sigma, offset p_a (the drained layer).
  - {name: contact_pressure_spread, type: final, of: touch_pressure_spread}
  - {name: contact_force, type: final, of: touch_force}
  - {name: contact_stress_rel_err, type: relative_error, of: contact_force, reference: sigma}
  - {name: pore_offset, type: final, of: touch_pore_offset}
  - {name: pore_offset_rel_err, type: relative_error, of: pore_offset, reference: p_a}
  - {name: effective_stress_rel_err, type: relative_error, of: touch_effective_force, reference: sigma - p_a}
  # While the ambient pressure is still zero, the layer has drained to zero under the block.
  - {name: pore_offset_before_ambient, type: at_time, of: touch_pore_offset, time: 2}
# The broker's interface Newton (docs/contact.md): the layer and the block send their contact
# surfaces' compliance, the broker reads back the forces it sent; it is the acceleration. (With
# IQN-ILS instead: 62 windows, two of them cut back, 9.9 iterations per window, at most 72.)
coupling:
  participants: [layer, block, contact]
  scheme: multi
  controller: contact
  window: 0.1
  max_iterations: 100
  meshes:
    - {name: layer_top, owner: layer, interface: touch}
    - {name: block_bottom, owner: block, interface: touch}
  data:
    - {name: layer_position, mesh: layer_top, components: 2, from: layer, to: [contact], quantity: position}
    - {name: layer_pressure, mesh: layer_top, components: 1, from: layer, to: [contact], quantity: pressure}
    - {name: block_position, mesh: block_bottom, components: 2, from: block, to: [contact], quantity: position}
    - {name: lambda, mesh: layer_top, components: 1, from: contact, to: [contact], quantity: multiplier}
    - {name: layer_force, mesh: layer_top, components: 2, from: contact, to: [layer, contact], quantity: force}
    - {name: layer_compliance, mesh: layer_top, components: 2, from: layer, to: [contact], quantity: compliance}
    - {name: layer_active, mesh: layer_top, components: 1, from: contact, to: [layer], quantity: active}
    - {name: block_force, mesh: block_bottom, components: 2, from: contact, to: [block, contact], quantity: force}
    - {name: block_compliance, mesh: block_bottom, components: 2, from: block, to: [contact], quantity: compliance}
  convergence:
    - {data: layer_position, absolute: 1.0e-10}
    - {data: block_position, absolute: 1.0e-10}
    - {data: layer_pressure, relative: 1.0e-7}
    - {data: lambda, relative: 1.0e-10, absolute: 1.0e-8}
  acceleration: {type: none}
participants:
  contact: {executable: contact_broker}
