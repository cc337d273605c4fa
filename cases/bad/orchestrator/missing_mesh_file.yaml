# expect: mesh file '.*nowhere.msh' not found
bodies:
  - name: block
    type: solid
    mesh: {file: nowhere.msh}
    material: {E: 1.0e6, nu: 0.3}
    boundary_conditions:
      - {boundary: left, type: displacement, value: [0, 0]}
      - {boundary: right, type: traction, value: [1, 0]}
