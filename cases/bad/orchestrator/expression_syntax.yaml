# expect: in expression \"sin\(x\" at column 6: expected '\)'
bodies:
  - name: block
    type: solid
    mesh: {rectangle: {origin: [0, 0], size: [1, 1]}, cells: [2, 2]}
    material: {E: 1.0e6, nu: 0.3}
    boundary_conditions:
      - {boundary: left, type: displacement, value: [0, 0]}
      - {boundary: right, type: traction, value: ["sin(x", 0]}
