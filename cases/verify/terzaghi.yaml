# Terzaghi's 1D consolidation: a column of height H, drained at the top, under a sudden total
# stress load at t = 0+, laterally confined and impermeable elsewhere. Nearly incompressible
# constituents (kappa = 1000 E). Compared with the series solution of linear Biot theory, with
# the Biot constants of the paper's mixture law linearised by hand (docs/poro.md):
#   c_v = (K0/mu) / (1/M + alpha^2/M_d) ~ 0.1 m^2/s, so t_d = c_v t / H^2 = t / 10 s.
# Comparison at t_d = 0.01, 0.1, 0.5, 1; the load is small (strain 1e-3), so finite deformation
# changes the answer by ~0.1 % only.
name: terzaghi
description: 1D consolidation against the analytic series (Terzaghi)
parameters:
  H: 1.0
  load: 1000
  td: 10.0        # H^2 / c_v in seconds (approximately: c_v is computed exactly by the reference)
time:
  mode: static
  step: 0.0005
  step_growth: 1.05
  max_step: 0.25
  end: td
  hit: [0.01*td, 0.1*td, 0.5*td, td]
bodies:
  - name: column
    type: poro
    mesh: {rectangle: {origin: [0, 0], size: [0.05, H]}, cells: [1, 40]}
    material:
      E: 1.0e6
      nu: 0.0
      kappa: 1.0e9
      eta: 1000
      porosity: 0.3
      permeability: 1.0e-10
      permeability_model: constant
    fluid: {viscosity: 1.0e-3, density: 1000}
    boundary_conditions:
      - {boundary: bottom, type: displacement, value: [0, 0]}
      - {boundary: left, type: displacement, components: x, value: [0]}
      - {boundary: right, type: displacement, components: x, value: [0]}
      - {boundary: top, type: traction, value: [0, -load]}
      - {boundary: top, type: fluid_pressure, value: [0]}
      - {boundary: bottom, type: fluid_velocity, components: normal, value: [0]}
      - {boundary: left, type: fluid_velocity, components: normal, value: [0]}
      - {boundary: right, type: fluid_velocity, components: normal, value: [0]}
    reference: {type: terzaghi, load: load, times: [0.01*td, 0.1*td, 0.5*td, td]}
monitors:
  - {name: settlement, type: point, body: column, point: [0, H], quantity: displacement, component: y, scale: -1}
  - {name: base_pressure, type: point, body: column, point: [0, 0], quantity: pressure}
study:
  # Without the undrained-limit stabilisation the first step overshoots near the drained top.
  variants: [{name: unstabilised, set: {bodies.column.stabilisation.undrained: 0}}]
output: {every: 10}
