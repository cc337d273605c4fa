# DFG benchmark 2D-2 (Schaefer & Turek 1996): periodic vortex shedding behind the cylinder,
# Re = 100 (Um = 1.5, mean inflow 1). The cylinder is cut from the grid (as in 2D-1), BDF2.
# Reference bands: cD_max 3.22 ... 3.24, cL_max 0.99 ... 1.01, St = D f / U_mean 0.295 ... 0.305.
# Long: run it from bench/ (bench/README.md), not in ctest.
name: schaefer_turek_2d2
description: DFG flow around a cylinder 2D-2 (Re = 100, periodic)
parameters: {H: 0.41, Umax: 1.5, t_periodic: 6}
time: {mode: dynamic, end: 8, step: 0.005}
bodies:
  - name: fluid
    type: fluid
    grid:  # D/h = 24 around the cylinder (37.5k unknowns): 46 min on one core
      origin: [0, 0]
      size: [2.2, H]
      x:
        - {to: 0.1, cells: 15, grading: 0.25}
        - {to: 0.35, cells: 60}
        - {to: 2.2, cells: 90, grading: 12}
      y:
        - {to: 0.1, cells: 15, grading: 0.25}
        - {to: 0.3, cells: 48}
        - {to: H, cells: 15, grading: 4}
    fluid: {viscosity: 1.0e-3, density: 1}
    embedded:
      - {name: cylinder, circle: {centre: [0.2, 0.2], radius: 0.05, segments: 512}}
    boundary_conditions:
      # The inflow ramps up over the first second (a smooth start).
      - {side: left, type: velocity, value: ["4*Umax*y*(H - y)/H^2*min(t, 1)", 0]}
      - {side: right, type: do_nothing}
monitors:
  - {name: drag, type: force, body: fluid, boundary: cylinder, component: x, scale: 2/(1^2*0.1), unit: '-'}
  - {name: lift, type: force, body: fluid, boundary: cylinder, component: y, scale: 2/(1^2*0.1), unit: '-'}
metrics:
  - {name: drag_max, type: max, of: drag, from: t_periodic}
  - {name: lift_max, type: max, of: lift, from: t_periodic}
  - {name: lift_period, type: period, of: lift, from: t_periodic}
  - {name: strouhal, type: expression, of: "0.1/(1*lift_period)"}
  - {name: drag_max_rel_error, type: relative_error, of: drag_max, reference: 3.23}
  - {name: lift_max_rel_error, type: relative_error, of: lift_max, reference: 1.0}
  - {name: strouhal_rel_error, type: relative_error, of: strouhal, reference: 0.3}
output: {every: 20}
