# Several contact pairs in one scene: two independent pairs of blocks side by side (non-matching
# meshes), pressed by different prescribed displacements; one broker resolves both interfaces.
# Each pair's contact pressure must be uniform, and the second pair (pressed twice as far) carries
# twice the pressure. Five participants.
name: contact_pairs
description: two contact pairs, one broker, five participants
parameters:
  E: 1000
  nu: 0.3
  delta: 0.002
curves:
  ramp: {expression: t}
time: {mode: static, end: 1.0, step: 1.0}
bodies:
  - name: lower_a
    type: solid
    mesh: {rectangle: {origin: [0, 0], size: [1, 0.5]}, cells: [5, 2]}
    material: {E: E, nu: nu}
    boundary_conditions:
      - {boundary: bottom, type: displacement, components: y, value: [0]}
      - {boundary: bottom_left, type: displacement, components: x, value: [0]}
  - name: upper_a
    type: solid
    mesh: {rectangle: {origin: [0, 0.5], size: [1, 0.5]}, cells: [3, 2]}
    material: {E: E, nu: nu}
    boundary_conditions:
      - {boundary: top, type: displacement, components: y, value: [-delta], curve: ramp}
      - {boundary: top_left, type: displacement, components: x, value: [0]}
  - name: lower_b
    type: solid
    mesh: {rectangle: {origin: [2, 0], size: [1, 0.5]}, cells: [4, 2]}
    material: {E: E, nu: nu}
    boundary_conditions:
      - {boundary: bottom, type: displacement, components: y, value: [0]}
      - {boundary: bottom_left, type: displacement, components: x, value: [0]}
  - name: upper_b
    type: solid
    mesh: {rectangle: {origin: [2, 0.5], size: [1, 0.5]}, cells: [7, 2]}
    material: {E: E, nu: nu}
    boundary_conditions:
      - {boundary: top, type: displacement, components: y, value: [-2*delta], curve: ramp}
      - {boundary: top_left, type: displacement, components: x, value: [0]}
interfaces:
  - {name: a, type: contact, between: [lower_a.top, upper_a.bottom]}
  - {name: b, type: contact, between: [lower_b.top, upper_b.bottom]}
# The broker's interface Newton for both pairs (docs/contact.md): 12 coupling iterations where
# IQN-ILS took 68.
coupling:
  participants: [lower_a, upper_a, lower_b, upper_b, contact]
  scheme: multi
  controller: contact
  window: 1.0
  max_iterations: 150
  meshes:
    - {name: la_a, owner: lower_a, interface: a}
    - {name: ua_a, owner: upper_a, interface: a}
    - {name: la_b, owner: lower_b, interface: b}
    - {name: ua_b, owner: upper_b, interface: b}
  data:
    - {name: la_a_x, mesh: la_a, components: 2, from: lower_a, to: [contact], quantity: position}
    - {name: ua_a_x, mesh: ua_a, components: 2, from: upper_a, to: [contact], quantity: position}
    - {name: lambda_a, mesh: la_a, components: 1, from: contact, to: [contact], quantity: multiplier}
    - {name: la_a_f, mesh: la_a, components: 2, from: contact, to: [lower_a, contact], quantity: force}
    - {name: lower_a_compliance, mesh: la_a, components: 2, from: lower_a, to: [contact], quantity: compliance}
    - {name: ua_a_f, mesh: ua_a, components: 2, from: contact, to: [upper_a, contact], quantity: force}
    - {name: upper_a_compliance, mesh: ua_a, components: 2, from: upper_a, to: [contact], quantity: compliance}
    - {name: la_b_x, mesh: la_b, components: 2, from: lower_b, to: [contact], quantity: position}
    - {name: ua_b_x, mesh: ua_b, components: 2, from: upper_b, to: [contact], quantity: position}
    - {name: lambda_b, mesh: la_b, components: 1, from: contact, to: [contact], quantity: multiplier}
    - {name: la_b_f, mesh: la_b, components: 2, from: contact, to: [lower_b, contact], quantity: force}
    - {name: lower_b_compliance, mesh: la_b, components: 2, from: lower_b, to: [contact], quantity: compliance}
    - {name: ua_b_f, mesh: ua_b, components: 2, from: contact, to: [upper_b, contact], quantity: force}
    - {name: upper_b_compliance, mesh: ua_b, components: 2, from: upper_b, to: [contact], quantity: compliance}
  convergence:
    - {data: lambda_a, relative: 1.0e-10, absolute: 1.0e-10}
    - {data: la_a_x, absolute: 1.0e-12}
    - {data: ua_a_x, absolute: 1.0e-12}
    - {data: lambda_b, relative: 1.0e-10, absolute: 1.0e-10}
    - {data: la_b_x, absolute: 1.0e-12}
    - {data: ua_b_x, absolute: 1.0e-12}
  acceleration: {type: none}
participants:
  contact: {executable: contact_broker}
