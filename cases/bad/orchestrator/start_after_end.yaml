# expect: :[0-9]+:[0-9]+: error: coupling.start = 5.000000 is not before the end time 1.000000
# A start time after the end points at 'start:'.
name: start_after_end
description: Dirichlet-Neumann coupling of two solid_solver participants
curves:
  ramp: {expression: t}
time: {mode: static, end: 1.0, step: 0.5}
bodies:
  - name: lower
    type: solid
    mesh: {rectangle: {origin: [0, 0], size: [1, 0.5]}, cells: [4, 2]}
    material: {model: neo_hookean, E: 1000, nu: 0.3}
    boundary_conditions:
      - {boundary: bottom, type: displacement, value: [0, 0]}
  - name: upper
    type: solid
    mesh: {rectangle: {origin: [0, 0.5], size: [1, 0.5]}, cells: [4, 2]}
    material: {model: neo_hookean, E: 1000, nu: 0.3}
    boundary_conditions:
      - {boundary: top, type: traction, value: [40, -60], curve: ramp}
interfaces:
  - {name: glue, type: tied, between: [lower.top, upper.bottom]}
monitors:
  - {name: tip_ux, type: point, body: upper, point: [1, 1], component: x}
  - {name: tip_uy, type: point, body: upper, point: [1, 1], component: y}
coupling:
  start: 5
  participants: [lower, upper]
  scheme: serial-implicit
  first: lower
  window: 0.5
  max_iterations: 60
  meshes:
    - {name: glue, owner: lower, interface: glue}
  data:
    - {name: glue_displacement, mesh: glue, components: 2, from: lower, to: [upper], quantity: displacement}
    - {name: glue_force, mesh: glue, components: 2, from: upper, to: [lower], quantity: force}
  convergence:
    - {data: glue_displacement, relative: 1.0e-10}
    - {data: glue_force, relative: 1.0e-10}
  acceleration: {type: iqn-ils, initial_relaxation: 0.5, reuse: 4}
