# Bad input: a negative Young's modulus.
bodies:
  - name: plate
    type: solid
    mesh: {rectangle: {origin: [0, 0], size: [1, 1]}, cells: [2, 2]}
    material: {E: -1e6, nu: 0.3}
