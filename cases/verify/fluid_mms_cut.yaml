# The manufactured solution of fluid_mms_fitted.yaml on a domain whose boundary cuts the grid:
# the box minus a disc (Nitsche velocity data on the disc, ghost penalty on its cut cells).
# The shift variants move a straight boundary (the box minus a lower block whose top edge lies
# just below a grid line) so that the smallest cut fraction runs from 0.5 down to 1e-8: the
# velocity error and the condition number must not care (cut_error_spread, cond_spread).
name: fluid_mms_cut
description: manufactured Navier-Stokes solution on cut grids, rates and robustness to small cuts
parameters: {k: pi/1.3, h: 1/16}
time: {mode: steady, end: 1, step: 1}
bodies:
  - name: fluid
    type: fluid
    grid: {origin: [0, 0], size: [1, 1], cells: [8, 8]}
    fluid: {viscosity: 0.05, density: 1}
    manufactured:
      velocity: ["sin(k*x)*cos(k*y)", "-cos(k*x)*sin(k*y)"]
      pressure: "0.5*cos(k*x)*cos(k*y)"
    embedded:
      - {name: disc, circle: {centre: [0.47, 0.53], radius: 0.21, segments: 512}}
    boundary_conditions:
      - {side: left, type: velocity}
      - {side: bottom, type: velocity}
      - {side: top, type: velocity}
      - {side: right, type: traction}
study:
  refinement: {cells: [[8, 8], [16, 16], [32, 32], [64, 64], [128, 128]]}
  variants:
    - {name: shift1, set: {bodies.fluid.grid.cells: [16, 16], bodies.fluid.condition_estimate: true, bodies.fluid.embedded: [{name: block, polygon: [[0, 0], [1, 0], [1, "4*h - 0.5*h"], [0, "4*h - 0.5*h"]]}]}}
    - {name: shift2, set: {bodies.fluid.grid.cells: [16, 16], bodies.fluid.condition_estimate: true, bodies.fluid.embedded: [{name: block, polygon: [[0, 0], [1, 0], [1, "4*h - 0.1*h"], [0, "4*h - 0.1*h"]]}]}}
    - {name: shift3, set: {bodies.fluid.grid.cells: [16, 16], bodies.fluid.condition_estimate: true, bodies.fluid.embedded: [{name: block, polygon: [[0, 0], [1, 0], [1, "4*h - 1e-2*h"], [0, "4*h - 1e-2*h"]]}]}}
    - {name: shift4, set: {bodies.fluid.grid.cells: [16, 16], bodies.fluid.condition_estimate: true, bodies.fluid.embedded: [{name: block, polygon: [[0, 0], [1, 0], [1, "4*h - 1e-3*h"], [0, "4*h - 1e-3*h"]]}]}}
    - {name: shift5, set: {bodies.fluid.grid.cells: [16, 16], bodies.fluid.condition_estimate: true, bodies.fluid.embedded: [{name: block, polygon: [[0, 0], [1, 0], [1, "4*h - 1e-4*h"], [0, "4*h - 1e-4*h"]]}]}}
    - {name: shift6, set: {bodies.fluid.grid.cells: [16, 16], bodies.fluid.condition_estimate: true, bodies.fluid.embedded: [{name: block, polygon: [[0, 0], [1, 0], [1, "4*h - 1e-5*h"], [0, "4*h - 1e-5*h"]]}]}}
    - {name: shift7, set: {bodies.fluid.grid.cells: [16, 16], bodies.fluid.condition_estimate: true, bodies.fluid.embedded: [{name: block, polygon: [[0, 0], [1, 0], [1, "4*h - 1e-6*h"], [0, "4*h - 1e-6*h"]]}]}}
    - {name: shift8, set: {bodies.fluid.grid.cells: [16, 16], bodies.fluid.condition_estimate: true, bodies.fluid.embedded: [{name: block, polygon: [[0, 0], [1, 0], [1, "4*h - 1e-7*h"], [0, "4*h - 1e-7*h"]]}]}}
    - {name: shift9, set: {bodies.fluid.grid.cells: [16, 16], bodies.fluid.condition_estimate: true, bodies.fluid.embedded: [{name: block, polygon: [[0, 0], [1, 0], [1, "4*h - 1e-8*h"], [0, "4*h - 1e-8*h"]]}]}}
    - {name: shift10, set: {bodies.fluid.grid.cells: [16, 16], bodies.fluid.condition_estimate: true, bodies.fluid.embedded: [{name: block, polygon: [[0, 0], [1, 0], [1, "4*h - 0.3*h"], [0, "4*h - 0.3*h"]]}]}}
metrics:
  - {name: cut_error_spread, type: spread, of: "shift*_vel_l2_error"}
  - {name: cond_spread, type: median_spread, of: "shift*_condition_number"}
output: {every: 0}
