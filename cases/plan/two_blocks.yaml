# expect-participants: solid_solver=solid_solver
# Two solid blocks without interfaces: one field, so one solid_solver runs them uncoupled.
bodies:
  - name: upper
    type: solid
    mesh: {rectangle: {origin: [0, 1], size: [1, 1]}, cells: [2, 2]}
    material: {E: 1.0e6, nu: 0.3}
    boundary_conditions:
      - {boundary: top, type: displacement, value: [0, 0]}
  - name: lower
    type: solid
    mesh: {rectangle: {origin: [0, 0], size: [1, 1]}, cells: [2, 2]}
    material: {E: 1.0e6, nu: 0.3}
    boundary_conditions:
      - {boundary: bottom, type: displacement, value: [0, 0]}
