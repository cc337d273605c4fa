# A comparison time that is not a step time.
time: {mode: static, step: 0.5, end: 1}
bodies:
  - name: layer
    type: poro
    mesh: {rectangle: {origin: [0, 0], size: [1.0e-3, 1.0e-4]}, cells: [4, 2]}
    fluid: {viscosity: 1.0e-3}
    material: {E: 0.25e6, nu: 0.0, kappa: 0.8e6, eta: 1.0e3, porosity: 0.5, permeability: 4.6e-10}
    boundary_conditions:
      - {boundary: bottom, type: displacement, value: [0, 0]}
      - {boundary: top, type: traction, value: [0, -1.0e3]}
    reference: {type: terzaghi, load: 1.0e3, times: [0.3]}
