# Without the porosity penalty (eta = 0) a squeeze of 2 MPa closes the pores of a 0.25 MPa layer:
# no porosity in (0, 1) carries the pore pressure any more.
time: {mode: static, step: 1, end: 1, max_cutbacks: 2}
bodies:
  - name: layer
    type: poro
    mesh: {rectangle: {origin: [0, 0], size: [1.0e-3, 1.0e-4]}, cells: [4, 2]}
    fluid: {viscosity: 1.0e-3}
    material: {E: 0.25e6, nu: 0.0, kappa: 0.8e6, eta: 0, porosity: 0.5, permeability: 4.6e-10}
    boundary_conditions:
      - {boundary: bottom, type: displacement, value: [0, 0]}
      - {boundary: left, type: displacement, components: x, value: [0]}
      - {boundary: right, type: displacement, components: x, value: [0]}
      - {boundary: top, type: traction, value: [0, -2.0e6]}
