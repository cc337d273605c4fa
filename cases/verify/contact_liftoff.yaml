# Lift-off: the Hertz geometry on coarse meshes, the cylinder's top pushed down to 2 delta and then
# pulled up past its initial position. The active set grows while loading, shrinks while
# unloading and is empty once the cylinder lifts off; the broker reports the active-set changes of
# every window (coupling report `active_set_changes`).
name: contact_liftoff
description: "load past contact, then unload past zero (active set grows, then empties)"
parameters:
  E: 1000
  nu: 0.3
  delta: 0.006
curves:
  ramp: {table: [[0, 0], [1, 2], [2, -1]]}
time: {mode: static, end: 2.0, step: 0.25}
bodies:
  - name: block
    type: solid
    mesh: {file: ../meshes/hertz_block_coarse.msh}
    material: {E: E, nu: nu}
    boundary_conditions:
      - {boundary: bottom, type: displacement, value: [0, 0]}
  - name: cylinder
    type: solid
    mesh: {file: ../meshes/hertz_cylinder_coarse.msh}
    material: {E: E, nu: nu}
    boundary_conditions:
      - {boundary: top, type: displacement, components: y, value: [-delta], curve: ramp}
      - {boundary: centre, type: displacement, components: x, value: [0]}
interfaces:
  - {name: touch, type: contact, between: [block.top, cylinder.arc], search_distance: 0.05}
# The broker's interface Newton (docs/contact.md): each solid sends its contact surface's
# compliance and the broker reads back the forces it sent, so it solves the contact conditions on
# the bodies' linearised answer; it is the acceleration (type none).
coupling:
  participants: [block, cylinder, contact]
  scheme: multi
  controller: contact
  window: 0.25
  max_iterations: 200
  meshes:
    - {name: block_top, owner: block, interface: touch}
    - {name: cylinder_arc, owner: cylinder, interface: touch}
  data:
    - {name: block_position, mesh: block_top, components: 2, from: block, to: [contact], quantity: position}
    - {name: cylinder_position, mesh: cylinder_arc, components: 2, from: cylinder, to: [contact], quantity: position}
    - {name: lambda, mesh: block_top, components: 1, from: contact, to: [contact], quantity: multiplier}
    - {name: block_force, mesh: block_top, components: 2, from: contact, to: [block, contact], quantity: force}
    - {name: block_compliance, mesh: block_top, components: 2, from: block, to: [contact], quantity: compliance}
    - {name: cylinder_force, mesh: cylinder_arc, components: 2, from: contact, to: [cylinder, contact], quantity: force}
    - {name: cylinder_compliance, mesh: cylinder_arc, components: 2, from: cylinder, to: [contact], quantity: compliance}
  convergence:
    - {data: block_position, absolute: 1.0e-10}
    - {data: cylinder_position, absolute: 1.0e-10}
    - {data: lambda, relative: 1.0e-8}
  acceleration: {type: none}
participants:
  contact: {executable: contact_broker}
