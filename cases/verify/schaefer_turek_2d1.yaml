# DFG benchmark 2D-1 (Schaefer & Turek 1996): steady flow around a cylinder in a channel, Re = 20.
# The cylinder is cut from a Cartesian grid (refined around it); its no-slip condition is imposed
# by Nitsche's method. Drag and lift coefficients cD = 2 Fx / (rho Um^2 D), cL = 2 Fy / (rho Um^2 D)
# with the mean inflow Um = 0.2 and D = 0.1; dp = p(0.15, 0.2) - p(0.25, 0.2).
# Reference values: cD = 5.57953, cL = 0.010619, dp = 0.117520 (John & Matthies 2001 / the
# FEATFLOW reference computations).
name: schaefer_turek_2d1
description: DFG flow around a cylinder 2D-1 (Re = 20) with the cylinder cut from the grid
parameters: {H: 0.41, Umax: 0.3}
time: {mode: steady, end: 1, step: 1}
bodies:
  - name: fluid
    type: fluid
    grid:
      origin: [0, 0]
      size: [2.2, H]
      x:  # cells of 0.25/80 = 0.003125 around the cylinder (D/h = 32), graded away from it
        - {to: 0.1, cells: 20, grading: 0.25}
        - {to: 0.35, cells: 80}
        - {to: 2.2, cells: 120, grading: 16}
      y:
        - {to: 0.1, cells: 20, grading: 0.25}
        - {to: 0.3, cells: 64}
        - {to: H, cells: 20, grading: 4}
    fluid: {viscosity: 1.0e-3, density: 1}
    embedded:
      - {name: cylinder, circle: {centre: [0.2, 0.2], radius: 0.05, segments: 512}}
    boundary_conditions:
      - {side: left, type: velocity, value: ["4*Umax*y*(H - y)/H^2", 0]}
      - {side: right, type: do_nothing}
monitors:
  - {name: drag, type: force, body: fluid, boundary: cylinder, component: x, scale: 2/(0.2^2*0.1), unit: '-'}
  - {name: lift, type: force, body: fluid, boundary: cylinder, component: y, scale: 2/(0.2^2*0.1), unit: '-'}
  - {name: dp, type: pressure_difference, body: fluid, point: [0.15, 0.2], to: [0.25, 0.2]}
metrics:
  - {name: drag_rel_error, type: relative_error, of: drag, reference: 5.57953}
  - {name: lift_rel_error, type: relative_error, of: lift, reference: 0.010619}
  - {name: dp_rel_error, type: relative_error, of: dp, reference: 0.117520}
output: {every: 0}
