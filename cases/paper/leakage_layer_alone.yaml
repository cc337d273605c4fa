# The leakage test's layer alone: the loads of cases/paper/leakage.yaml applied directly to the
# roughness layer (the fluid's stress on its exposed top, S1's stress as a uniform traction on the
# part S1 covers, the base rigid). What the coupled scene adds is S1's non-uniform contact stress
# and the fluid's pressure field; docs/paper-scenes.md compares the two.
# Run it: ./asperity run cases/paper/leakage_layer_alone.yaml  (a few seconds)
name: leakage_layer_alone
description: the leakage test's roughness layer with the loads applied directly
parameters:
  l: 0.01         # length of the base and the layer (m)
  h: 1.0e-3       # base height
  delta: 1.0e-4   # layer height
  a: 5.0e-3       # width and height of S1
  b: 4.0e-3       # top of the fluid (from the base's bottom)
  c: 2.5e-3       # reservoir width
  p_in: 1.0e4     # fluid stress on Gamma_in (Pa)
  y1: h + delta   # the layer's top, S1's bottom
curves:
  # the fluid stress: a linear ramp to 10 kPa by t = 5 s, then held
  fluid_stress: {table: [[0, 0], [5, 1], [12, 1]]}
  # the solid stress (kPa): ramped to the first level with the fluid stress, then each level held
  # until the next second, the step to the next level ramped over 0.2 s (4 windows)
  solid_stress:
    table: [[0, 0], [5, 15], [6, 15], [6.2, 45], [7, 45], [7.2, 75], [8, 75], [8.2, 105], [9, 105],
            [9.2, 135], [10, 135], [10.2, 165], [11, 165], [11.2, 195], [12, 195]]
time: {mode: static, end: 12, step: 0.05}
bodies:
  - name: layer
    type: poro
    mesh:
      rectangle: {origin: [0, h], size: [l, delta]}
      cells: [100, 4]
      boundaries:
        - {name: top_left, of: [top], from: [0, y1], to: [c, y1]}
        - {name: top_mid, of: [top], from: [c, y1], to: [c + a, y1]}
        - {name: top_right, of: [top], from: [c + a, y1], to: [l, y1]}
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
    boundary_conditions:
      - {boundary: left, type: displacement, value: [0, 0]}
      - {boundary: right, type: displacement, value: [0, 0]}
      - {boundary: left, type: fluid_velocity, components: normal, value: [0]}
      - {boundary: right, type: fluid_velocity, components: normal, value: [0]}
      - {boundary: bottom, type: displacement, value: [0, 0]}
      - {boundary: bottom, type: no_outflow}
      # the fluid's stress on the exposed top: p_in on the inflow side, zero on the outflow side
      - {boundary: top_left, type: traction, value: [0, -p_in], curve: fluid_stress}
      - {boundary: top_left, type: fluid_pressure, value: [p_in], curve: fluid_stress}
      - {boundary: top_right, type: fluid_pressure, value: [0]}
      # S1's stress applied directly, uniform, on an impermeable top (S1's rubber is not simulated)
      - {boundary: top_mid, type: traction, value: [0, -1000], curve: solid_stress}
      - {boundary: top_mid, type: no_outflow}
    sections: [{name: A-A, from: [0.5*l, h], to: [0.5*l, y1]}]
    # the 1D reduction of docs/poro.md over the part S1 squeezes (from p_in at its left end to 0)
    reference: {type: layer_leak, section: A-A, stress_boundary: top_mid, inlet: top_left, outlet: top_right,
                length: a, times: [6, 7, 8, 9, 10, 11, 12]}
monitors:
  - {name: leak_rate, type: leak_rate, body: layer, section: A-A, scale: 1.0e6}
  - {name: layer_settlement, type: point, body: layer, point: [0.5*l, y1], component: y, scale: -1}
metrics:
  - {name: stationary_leak, type: at_times, of: leak_rate, times: [6, 7, 8, 9, 10, 11, 12]}
  - {name: stress_levels_kPa, type: at_times, of: solid_stress, times: [6, 7, 8, 9, 10, 11, 12]}
plots:
  - {name: stationary_leak, type: metrics_xy, x: stress_levels_kPa, y: stationary_leak,
     xlabel: "solid stress [kPa]", ylabel: "stationary leak [mm^2/s per unit depth]", log_y: true}
output: {every: 20}
