# Bad input: Poisson's ratio 0.5 (incompressible) is outside the law's range.
bodies:
  - name: plate
    type: solid
    mesh: {rectangle: {origin: [0, 0], size: [1, 1]}, cells: [2, 2]}
    material: {E: 1.0e6, nu: 0.5}
