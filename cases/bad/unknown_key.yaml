# Bad input: a misspelt key.
bodies:
  - name: plate
    type: solid
    mesh: {rectangle: {origin: [0, 0], size: [1, 1]}, cells: [2, 2]}
    material: {E: 1.0e6, nu: 0.3, densty: 1000}
