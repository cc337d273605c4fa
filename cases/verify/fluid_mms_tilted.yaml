# The manufactured solution of fluid_mms_fitted.yaml in a tilted channel whose cut walls (two
# bodies reaching beyond the box) meet the traction outlet on the right and the velocity inlet on
# the left. Where a wall meets the outlet, the traction must be integrated over the fluid part of
# the cut cell's side only (docs/fluid.md): integrated over the whole side, a load on the part
# inside the wall set a pressure offset there and the pressure L2 rate fell to 0.60 at 128 x 128
# (issue 21); now 1.89.
name: fluid_mms_tilted
description: manufactured Navier-Stokes in a tilted cut channel with a traction outlet
parameters: {k: pi/1.3, s: 0.3}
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
      # the walls y = 0.2 + s x and y = 0.65 + s x
      - {name: low, beyond_box: true, polygon: [[-0.1, -0.1], [1.1, -0.1], [1.1, 0.2 + 1.1*s], [-0.1, 0.2 - 0.1*s]]}
      - {name: high, beyond_box: true, polygon: [[-0.1, 0.65 - 0.1*s], [1.1, 0.65 + 1.1*s], [1.1, 1.5], [-0.1, 1.5]]}
    boundary_conditions:
      - {side: left, type: velocity}
      - {side: right, type: traction}
study:
  refinement: {cells: [[8, 8], [16, 16], [32, 32], [64, 64], [128, 128]]}
output: {every: 0}
