# The no-collision paradox (issue 23, test 1, smooth wall): a flat-bottomed block of width L,
# pushed by a constant force F (per unit depth) towards a smooth wall through a viscous film. The
# fluid must be squeezed out of the gap h, and lubrication theory gives F = mu V L^3 / h^3, so
#     1 / (2 h^2) = 1 / (2 h0^2) + F t / (mu L^3):
# the gap falls as t^(-1/2) and never closes. The real (Stokes) film of finite width carries more
# force than the lubrication value, F h^3 / (mu V L^3) = 1 + c h / L with c about 4.6
# (docs/fluid.md, squeeze film), so the measured rate of 1 / (2 h^2) is below F / (mu L^3) by
# that factor at the gap of the time. The block's top is outside the fluid; it is stiff and light
# (inertia is 1e-3 of the load), held sideways at its top.
name: no_collision_smooth
description: block pushed onto a smooth wall through a viscous film; the gap follows lubrication
parameters:
  L: 1
  F: 100
  mu: 1
  h0: 0.1
time: {mode: dynamic, end: 4.0, step: 0.05, theta: 1.0, hit: [1.5, 2.75, 4.0]}
bodies:
  - name: fluid
    type: fluid
    grid:
      origin: [-1, 0]
      size: [2, 0.4]
      x: [{to: -0.6, cells: 8}, {to: 0.6, cells: 48}, {to: 1, cells: 8}]
      y: [{to: 0.12, cells: 24}, {to: 0.4, cells: 8, grading: 3}]
    fluid: {viscosity: mu, density: 1}
    time_scheme: backward_euler
    boundary_conditions:
      - {side: left, type: do_nothing}
      - {side: right, type: do_nothing}
      - {side: top, type: velocity, components: normal}
  - name: block
    type: solid
    mesh: {rectangle: {origin: [-0.5*L, h0], size: [L, 0.5]}, cells: [12, 4]}
    material: {E: 1.0e7, nu: 0.3, density: 100}
    boundary_conditions:
      - {boundary: top, type: traction, value: [0, -F/L]}
      - {boundary: top, type: displacement, components: x, value: [0]}
interfaces:
  - {name: wet, type: fsi, between: [fluid.block, block.outline], beyond_box: true}
monitors:
  - {name: settlement, type: point, body: block, point: [0, h0], component: y}
metrics:
  - {name: settlements, type: at_times, of: settlement, times: [1.5, 2.75, 4.0]}
  - {name: s1, type: at_time, of: settlement, time: 1.5}
  - {name: s2, type: at_time, of: settlement, time: 2.75}
  - {name: s3, type: at_time, of: settlement, time: 4.0}
  - {name: gap_end, type: expression, of: h0 + s3}
  # k over [1.5, 2.75] and [2.75, 4] at their mean gaps, extrapolated linearly to h -> 0.
  - {name: k_early, type: expression, of: "(1/(2*(h0 + s2)^2) - 1/(2*(h0 + s1)^2))/(1.25*F/(mu*L^3))"}
  - {name: k_late, type: expression, of: "(1/(2*(h0 + s3)^2) - 1/(2*(h0 + s2)^2))/(1.25*F/(mu*L^3))"}
  - {name: gap_early, type: expression, of: "h0 + 0.5*(s1 + s2)"}
  - {name: gap_late, type: expression, of: "h0 + 0.5*(s2 + s3)"}
  - {name: lubrication_limit, type: expression, of: "k_late - (k_early - k_late)/(gap_early - gap_late)*gap_late"}
  - {name: lubrication_limit_error, type: expression, of: "abs(lubrication_limit - 1)"}
  # The end correction c of F h^3 / (mu V L^3) = 1 + c h / L implied by the late interval.
  - {name: end_correction, type: expression, of: "(1/k_late - 1)*L/gap_late"}
coupling:
  participants: [fluid, block]
  scheme: serial-implicit
  first: block
  window: 0.05
  max_iterations: 60
  meshes:
    - {name: wet, owner: block, interface: wet}
  data:
    - {name: wet_displacement, mesh: wet, components: 2, from: block, to: [fluid], quantity: displacement}
    - {name: wet_velocity, mesh: wet, components: 2, from: block, to: [fluid], quantity: velocity}
    - {name: wet_force, mesh: wet, components: 2, from: fluid, to: [block], quantity: force}
  convergence:
    - {data: wet_displacement, relative: 1.0e-8, absolute: 1.0e-14}
    - {data: wet_force, relative: 1.0e-8}
  acceleration: {type: iqn-ils, initial_relaxation: 0.5, reuse: 4}
output: {every: 10}
