# A rigid flat plate of width L approaches a wall at constant speed V (quasi-steady Stokes flow,
# time.mode static: each step solves the stationary problem in the current geometry with the
# plate's velocity as Nitsche data). Lubrication theory gives the force per unit depth
# F' = mu V L^3 / h^3 (Reynolds equation, p = 6 mu V (L^2/4 - x^2) / h^3). The plate carries two
# small feet (height e, width w) at its ends: when they touch the wall the film between them is
# enclosed, becomes an island, is dropped, and the run goes on to the end without the fluid there.
name: squeeze_film
description: squeeze film under a plate approaching a wall; lubrication force; the gap closes
parameters: {L: 1, V: 1, mu: 1, h0: 0.1, e: 0.0005, w: 0.01, t_contact: 0.0995}
time: {mode: static, end: 0.1, step: 0.005, hit: [0.05, 0.075, t_contact]}
bodies:
  - name: fluid
    type: fluid
    grid:
      origin: [-1, 0]
      size: [2, 0.5]
      x: [{to: -0.55, cells: 15, grading: 0.3}, {to: 0.55, cells: 110}, {to: 1, cells: 15, grading: 3.3}]
      y: [{to: 0.16, cells: 32}, {to: 0.5, cells: 20, grading: 5}]
    fluid: {viscosity: mu, density: 1.0e-3}
    embedded:
      - name: plate
        polygon: [[-0.5*L, h0 - e], [-0.5*L + w, h0 - e], [-0.5*L + w, h0], [0.5*L - w, h0], [0.5*L - w, h0 - e],
                  [0.5*L, h0 - e], [0.5*L, h0 + 0.1], [-0.5*L, h0 + 0.1]]
        motion: {offset: [0, "-V*min(t, t_contact)"]}  # held once the feet touch
    boundary_conditions:
      - {side: left, type: do_nothing}
      - {side: right, type: do_nothing}
      - {side: top, type: do_nothing}
monitors:
  - {name: force, type: force, body: fluid, boundary: plate, component: y}
metrics:
  - {name: force_h005, type: at_time, of: force, time: 0.05}
  - {name: force_h0025, type: at_time, of: force, time: 0.075}
  # Against the lubrication value itself. The difference is the O(h/L) end correction of a plate
  # of finite width (mesh-converged: docs/fluid.md), so it halves with h/L but is not small:
  - {name: squeeze_force_error_h005, type: relative_error, of: force_h005, reference: mu*V*L^3/0.05^3}
  - {name: squeeze_force_error_h0025, type: relative_error, of: force_h0025, reference: mu*V*L^3/0.025^3}
  - {name: squeeze_force_error_max, type: max_of, of: "squeeze_force_error_h*"}
  # The lubrication limit: F h^3 / (mu V L^3) extrapolated linearly to h -> 0 from both gaps.
  - name: lubrication_limit
    type: expression
    of: "(2*force_h0025*0.025^3 - force_h005*0.05^3)/(mu*V*L^3)"
  - {name: lubrication_limit_error, type: expression, of: "abs(lubrication_limit - 1)"}
output: {every: 4}
