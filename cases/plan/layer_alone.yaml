# expect-participants: poro_solver=poro_solver
# A roughness layer alone: its solver runs uncoupled, nothing else is started.
bodies:
  - name: layer
    type: poro
    mesh: {rectangle: {origin: [0, 0], size: [1, 0.1]}, cells: [4, 1]}
    material: {E: 0.25e6, nu: 0.0, kappa: 0.8e6, eta: 1.0e3, porosity: 0.5, permeability: 4.6e-10}
    fluid: {viscosity: 1.0e-3}
    boundary_conditions:
      - {boundary: bottom, type: displacement, value: [0, 0]}
