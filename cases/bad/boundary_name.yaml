# Bad input: a boundary condition names a boundary the mesh does not have.
bodies:
  - name: plate
    type: solid
    mesh: {rectangle: {origin: [0, 0], size: [1, 1]}, cells: [2, 2]}
    material: {E: 1.0e6, nu: 0.3}
    boundary_conditions:
      - {boundary: left, type: displacement, value: [0, 0]}
      - {boundary: rigth, type: traction, value: [1, 0]}
