# The single-body reference of tied_blocks.yaml: the same nodes, one solid_solver.
name: tied_blocks_monolithic
curves:
  ramp: {expression: t}
time: {mode: static, end: 1.0, step: 0.5}
bodies:
  - name: block
    type: solid
    mesh: {rectangle: {origin: [0, 0], size: [1, 1]}, cells: [4, 4]}
    material: {model: neo_hookean, E: 1000, nu: 0.3}
    boundary_conditions:
      - {boundary: bottom, type: displacement, value: [0, 0]}
      - {boundary: top, type: traction, value: [40, -60], curve: ramp}
monitors:
  - {name: tip_ux, type: point, body: block, point: [1, 1], component: x}
  - {name: tip_uy, type: point, body: block, point: [1, 1], component: y}
