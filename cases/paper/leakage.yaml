# The paper's leakage test (section "Leakeage test", Figure fig:ex1): two water reservoirs joined
# only by the fluid-saturated roughness layer between a rubber block S1 and a hard base S2.
# Geometry and materials as the paper gives them (a = 5, b = 4, c = 2.5, l = 10, h = 1 mm,
# delta = 100 um); the choices the figure leaves open (the ramps, the layer ends' flow condition)
# are in docs/paper-scenes.md with a drawing. Four participants: the CutFEM fluid, S1, the layer,
# S2. Run it: ./asperity run cases/paper/leakage.yaml (7 minutes on 2 cores).
name: leakage
description: the paper's leakage test, leak rate through the roughness layer per contact stress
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
  - name: fluid
    type: fluid
    grid: {origin: [0, h], size: [l, b - h], cells: [101, 40]}  # the sides of S1 (2.5, 7.5 mm) off the grid lines
    fluid: {viscosity: 1.0e-3, density: 1000}
    boundary_conditions:
      - {side: left, type: traction, components: normal, value: [p_in, 0], curve: fluid_stress}
      - {side: right, type: traction, components: normal, value: [0, 0]}
      - {side: top, type: velocity, components: normal}
      - {side: bottom, type: velocity, components: normal}
  - name: s1
    type: solid
    mesh: {rectangle: {origin: [c, y1], size: [a, a]}, cells: [50, 25], grading: [1, 4]}
    material: {model: neo_hookean, E: 2.3e6, nu: 0.49, density: 1000}
    element: fbar
    boundary_conditions:
      - {boundary: left, type: displacement, components: x, value: [0]}
      - {boundary: right, type: displacement, components: x, value: [0]}
      - {boundary: top, type: displacement, components: x, value: [0]}
      - {boundary: top, type: traction, value: [0, -1000], curve: solid_stress}
  - name: layer
    type: poro
    mesh:
      rectangle: {origin: [0, h], size: [l, delta]}
      cells: [100, 4]
      boundaries: [{name: top_mid, of: [top], from: [c, y1], to: [c + a, y1]}]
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
    sections: [{name: A-A, from: [0.5*l, h], to: [0.5*l, y1]}]
  - name: s2
    type: solid
    mesh: {rectangle: {origin: [0, 0], size: [l, h]}, cells: [100, 4]}
    material: {model: neo_hookean, E: 2.3e9, nu: 0.3, density: 1000}
    boundary_conditions:
      - {boundary: bottom, type: displacement, value: [0, 0]}
      - {boundary: left, type: displacement, value: [0, 0]}
      - {boundary: right, type: displacement, value: [0, 0]}
interfaces:
  - {name: wet_layer, type: fpi, between: [fluid.layer, layer.outline], alpha_bj: 1, beyond_box: true}
  - {name: wet_s1, type: fsi, between: [fluid.s1, s1.outline], beyond_box: true}
  # S1 is held vertically only by the layer: the layer takes S1's displacement, S1 reads the
  # layer's force with a Robin spring of four times the layer's stiffness per area (E^P / delta),
  # anchored at its own accelerated displacement (read back): docs/coupling.md, "Robin ties"
  - {name: glue_s1, type: tied, between: [s1.bottom, layer.top_mid], robin_stiffness: 4 * 0.25e6 / delta}
  - {name: glue_s2, type: tied, between: [s2.top, layer.bottom]}
monitors:
  - {name: leak_rate, type: leak_rate, body: layer, section: A-A, scale: 1.0e6}
  - {name: dp_left, type: pressure_difference, body: fluid, point: [0.2*c, 0.9*b], to: [0.8*c, y1 + 0.2e-3]}
  - {name: dp_right, type: pressure_difference, body: fluid, point: [l - 0.2*c, 0.9*b], to: [l - 0.8*c, y1 + 0.2e-3]}
  - {name: layer_settlement, type: point, body: layer, point: [0.5*l, y1], component: y, scale: -1}
metrics:
  # the last leak of each level (mm^2/s per unit depth) and the levels themselves (kPa)
  - {name: stationary_leak, type: at_times, of: leak_rate, times: [6, 7, 8, 9, 10, 11, 12]}
  - {name: stress_levels_kPa, type: at_times, of: solid_stress, times: [6, 7, 8, 9, 10, 11, 12]}
  # the largest pressure drop inside a reservoir once the fluid stress is reached, over p_in
  - {name: dp_left_max, type: max_abs, of: dp_left, from: 5}
  - {name: dp_right_max, type: max_abs, of: dp_right, from: 5}
  - {name: reservoir_dp_max, type: max_of, of: dp_*_max}
  - {name: reservoir_dp_rel_max, type: expression, of: reservoir_dp_max / p_in}
plots:
  # the paper's Figure fig:ex1_leakage (right) and Figures fig:ex1_visualization, fig:ex1_porosity
  - {name: stationary_leak, type: metrics_xy, x: stress_levels_kPa, y: stationary_leak,
     xlabel: "solid stress [kPa]", ylabel: "stationary leak [mm^2/s per unit depth]", log_y: true}
  - {name: layer_fields, type: fields, body: layer, fields: [pressure, porosity],
     times: [6, 7, 8, 9, 10, 11, 12], stretch: 10}
coupling:
  participants: [fluid, s1, layer, s2]
  scheme: multi
  controller: layer
  window: 0.05
  max_iterations: 150
  meshes:
    - {name: layer_outline, owner: layer, interface: wet_layer}
    - {name: s1_outline, owner: s1, interface: wet_s1}
    - {name: glue_top, owner: s1, interface: glue_s1}
    - {name: glue_bottom, owner: s2, interface: glue_s2}
  data:
    - {name: layer_displacement, mesh: layer_outline, components: 2, from: layer, to: [fluid], quantity: displacement}
    - {name: layer_velocity, mesh: layer_outline, components: 2, from: layer, to: [fluid], quantity: velocity}
    - {name: layer_seepage, mesh: layer_outline, components: 2, from: layer, to: [fluid], quantity: seepage}
    - {name: layer_permeability, mesh: layer_outline, components: 1, from: layer, to: [fluid], quantity: permeability}
    - {name: layer_force, mesh: layer_outline, components: 2, from: fluid, to: [layer], quantity: force}
    - {name: layer_fluid_force, mesh: layer_outline, components: 2, from: fluid, to: [layer], quantity: fluid_force}
    - {name: s1_displacement, mesh: s1_outline, components: 2, from: s1, to: [fluid], quantity: displacement}
    - {name: s1_velocity, mesh: s1_outline, components: 2, from: s1, to: [fluid], quantity: velocity}
    - {name: s1_force, mesh: s1_outline, components: 2, from: fluid, to: [s1], quantity: force}
    - {name: top_displacement, mesh: glue_top, components: 2, from: s1, to: [layer, s1], quantity: displacement}
    - {name: top_force, mesh: glue_top, components: 2, from: layer, to: [s1], quantity: force}
    - {name: bottom_displacement, mesh: glue_bottom, components: 2, from: s2, to: [layer], quantity: displacement}
    - {name: bottom_force, mesh: glue_bottom, components: 2, from: layer, to: [s2], quantity: force}
  convergence:
    - {data: layer_seepage, relative: 1.0e-5}
    - {data: layer_fluid_force, relative: 1.0e-5}
    - {data: top_displacement, relative: 1.0e-6}
    - {data: top_force, relative: 1.0e-6}
    - {data: bottom_force, relative: 1.0e-6}
  acceleration: {type: iqn-ils, initial_relaxation: 0.5, reuse: 4}
output: {every: 5, checkpoint_every: 20}
