# A layer held at one corner only: free to rotate; the solve says the stiffness is singular.
name: layer_rotation_free
time: {mode: static, end: 1, step: 1}
bodies:
  - name: layer
    type: poro
    mesh: {rectangle: {origin: [0, 0], size: [1, 0.1]}, cells: [8, 2]}
    material: {E: 0.25e6, nu: 0.0, kappa: 0.8e6, eta: 1.0e3, porosity: 0.5, permeability: 4.6e-10}
    fluid: {viscosity: 1.0e-3}
    boundary_conditions:
      - {boundary: bottom_left, type: displacement, value: [0, 0]}
      - {boundary: top, type: traction, value: [1000, 0]}
