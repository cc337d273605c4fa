# Mandel's problem, plane strain: a specimen of half-width a and half-height b squeezed between
# rigid, frictionless, impermeable plates by a sudden force 2F per unit depth, drained at its free
# sides. Quarter model: symmetry at x = 0 and y = 0, the plate on top (its nodes share one vertical
# displacement), the drained side at x = a. The centre pressure first rises above its undrained
# value (Mandel-Cryer effect), then decays; compared with the analytic series (Abousleiman et al.
# 1996) using the Biot constants of the linearised mixture law (docs/poro.md).
name: mandel
description: Mandel's problem, centre pressure against the analytic series
parameters:
  a: 1.0
  b: 1.0
  F: 1000        # force on the quarter's plate per unit depth (2F in total)
  td: 9.0        # about a^2 / c (s)
time:
  mode: static
  step: 0.0025
  step_growth: 1.05
  max_step: 0.1
  end: td
  hit: [0.01*td, 0.05*td, 0.1*td, 0.2*td, 0.5*td, td]
bodies:
  - name: specimen
    type: poro
    mesh: {rectangle: {origin: [0, 0], size: [a, b]}, cells: [20, 20]}
    material:
      E: 1.0e6
      nu: 0.2
      kappa: 1.0e7
      eta: 1000
      porosity: 0.3
      permeability: 1.0e-10
      permeability_model: constant
    fluid: {viscosity: 1.0e-3}
    rigid_plates: [top]
    boundary_conditions:
      - {boundary: left, type: displacement, components: x, value: [0]}
      - {boundary: bottom, type: displacement, components: y, value: [0]}
      - {boundary: top, type: force, value: [0, -F]}
      - {boundary: left, type: fluid_velocity, components: normal, value: [0]}
      - {boundary: bottom, type: fluid_velocity, components: normal, value: [0]}
      - {boundary: top, type: no_outflow}
      - {boundary: right, type: fluid_pressure, value: [0]}
    reference: {type: mandel, force: F, times: [0.01*td, 0.05*td, 0.1*td, 0.2*td, 0.5*td, td]}
monitors:
  - {name: p_center, type: point, body: specimen, point: [0, 0], quantity: pressure}
  - {name: plate_settlement, type: point, body: specimen, point: [0, b], component: y, scale: -1}
output: {every: 10}
