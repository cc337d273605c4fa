# A misspelt boundary name.
bodies:
  - name: layer
    type: poro
    mesh: {rectangle: {origin: [0, 0], size: [1.0e-3, 1.0e-4]}, cells: [4, 2]}
    fluid: {viscosity: 1.0e-3}
    material: {E: 0.25e6, nu: 0.0, kappa: 0.8e6, eta: 1.0e3, porosity: 0.5, permeability: 4.6e-10}
    boundary_conditions:
      - {boundary: lefft, type: fluid_pressure, value: [1.0e4]}
