# Bad input: the broker's interface Newton reading a compliance with one component per node.
name: contact_patch
description: dual mortar patch test, three participants
parameters:
  E: 1000
  nu: 0.3
  delta: 0.002
curves:
  ramp: {expression: t}
time: {mode: static, end: 1.0, step: 1.0}
bodies:
  - name: lower
    type: solid
    mesh: {rectangle: {origin: [0, 0], size: [1, 0.5]}, cells: [5, 2]}
    material: {E: E, nu: nu}
    boundary_conditions:
      - {boundary: bottom, type: displacement, components: y, value: [0]}
      - {boundary: bottom_left, type: displacement, components: x, value: [0]}
  - name: upper
    type: solid
    mesh: {rectangle: {origin: [0, 0.5], size: [1, 0.5]}, cells: [3, 2]}
    material: {E: E, nu: nu}
    boundary_conditions:
      - {boundary: top, type: displacement, components: y, value: [-delta], curve: ramp}
      - {boundary: top_left, type: displacement, components: x, value: [0]}
interfaces:
  - {name: touch, type: contact, between: [lower.top, upper.bottom]}
# The broker's interface Newton (docs/contact.md): each solid sends its contact surface's
# compliance and the broker reads back the forces it sent, so it solves the contact conditions on
# the bodies' linearised answer; it is the acceleration (type none).
coupling:
  participants: [lower, upper, contact]
  scheme: multi
  controller: contact
  window: 1.0
  max_iterations: 100
  meshes:
    - {name: lower_top, owner: lower, interface: touch}
    - {name: upper_bottom, owner: upper, interface: touch}
  data:
    - {name: lower_position, mesh: lower_top, components: 2, from: lower, to: [contact], quantity: position}
    - {name: upper_position, mesh: upper_bottom, components: 2, from: upper, to: [contact], quantity: position}
    - {name: lambda, mesh: lower_top, components: 1, from: contact, to: [contact], quantity: multiplier}
    - {name: lower_force, mesh: lower_top, components: 2, from: contact, to: [lower, contact], quantity: force}
    - {name: lower_compliance, mesh: lower_top, components: 2, from: lower, to: [contact], quantity: compliance}
    - {name: upper_force, mesh: upper_bottom, components: 2, from: contact, to: [upper, contact], quantity: force}
    - {name: upper_compliance, mesh: upper_bottom, components: 1, from: upper, to: [contact], quantity: compliance}
  convergence:
    - {data: lower_position, absolute: 1.0e-12}
    - {data: upper_position, absolute: 1.0e-12}
    - {data: lambda, relative: 1.0e-10, absolute: 1.0e-10}
  acceleration: {type: none}
participants:
  contact: {executable: contact_broker}
