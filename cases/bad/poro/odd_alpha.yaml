# An odd exponent makes the c~ term negative in compression.
bodies:
  - name: layer
    type: poro
    mesh: {rectangle: {origin: [0, 0], size: [1.0e-3, 1.0e-4]}, cells: [4, 2]}
    fluid: {viscosity: 1.0e-3}
    material: {E: 0.25e6, nu: 0.0, c_tilde: 0.25e6, alpha: 7, kappa: 0.8e6, eta: 1.0e3, porosity: 0.5, permeability: 4.6e-10}
