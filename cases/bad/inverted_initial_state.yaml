# Bad input: the prescribed displacement applies in full at t = 0 and inverts the mesh at once.
bodies:
  - name: plate
    type: solid
    mesh: {rectangle: {origin: [0, 0], size: [1, 1]}, cells: [4, 4]}
    material: {E: 1.0, nu: 0.3}
    boundary_conditions:
      - {boundary: left, type: displacement, value: [0, 0]}
      - {boundary: right, type: displacement, value: [-3, 0]}
