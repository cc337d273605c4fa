# The paper's leakage layer alone (section 6.1): 10 mm long, 100 um high, the leakage-test
# poroelastic parameters, water. A uniform solid stress squeezes it from the top (an impermeable
# wall moving with the skeleton: no_outflow) while 10 kPa drive water along it from left to right.
# The solid stress steps up by 15 kPa every second (15 ... 195 kPa, as in the paper's figure);
# at the end of each level the leak rate through cross-section A-A is compared with the 1D
# reduction of docs/poro.md (uniform confined compression at the local pore pressure, Darcy
# along the layer): Q = H0 / (mu L) * integral of K(p) dp.
name: layer_squeeze
description: squeezed leakage layer, stationary leak rate against the 1D reduction
parameters:
  L: 0.01
  H: 1.0e-4
  dp: 1.0e4
  levels: 13
time:
  mode: static
  step: 0.25
  end: levels
  hit: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13]
bodies:
  - name: layer
    type: poro
    mesh: {rectangle: {origin: [0, 0], size: [L, H]}, cells: [100, 4]}
    material:
      E: 0.25e6
      nu: 0.0
      c_tilde: 0.25e6
      alpha: 8
      kappa: 0.8e6
      eta: 1.0e3
      porosity: 0.5
      permeability: 4.6e-10
      density: 1000
    fluid: {viscosity: 1.0e-3, density: 1000}
    sections:
      - {name: A-A, from: [0.5*L, 0], to: [0.5*L, H]}
      - {name: mid-cell, from: [0.705*L, 0], to: [0.705*L, H]}
    boundary_conditions:
      - {boundary: bottom, type: displacement, value: [0, 0]}
      - {boundary: left, type: displacement, components: x, value: [0]}
      - {boundary: right, type: displacement, components: x, value: [0]}
      - {boundary: top, type: traction, value: [0, "-15e3*min(ceil(t), levels)"]}
      - {boundary: top, type: no_outflow}
      - {boundary: bottom, type: fluid_velocity, components: normal, value: [0]}
      - {boundary: left, type: fluid_pressure, value: ["dp*min(2*t, 1)"]}
      - {boundary: right, type: fluid_pressure, value: [0]}
    reference: {type: layer_leak, section: A-A, stress_boundary: top, inlet: left, outlet: right,
                times: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13]}
monitors:
  - {name: leak_rate, type: leak_rate, body: layer, section: A-A}
  - {name: leak_rate_mid_cell, type: leak_rate, body: layer, section: mid-cell}
  - {name: porosity_top_mid, type: point, body: layer, point: [0.5*L, H], quantity: porosity}
  - {name: closure, type: point, body: layer, point: [0.5*L, H], component: y, scale: -1}
output: {every: 4}
