# A body force that is a pure gradient (issue 21, item 2): the box at rest, a disc cut from the
# grid, the exact flow u = 0 and p = sin(k x) sin(k y). Whatever velocity the discrete flow has is
# spurious: it measures how much the pressure's approximation error leaks into the velocity
# (through the pressure CIP's consistency error, weight h^3 / mu at rest). With water (rho/mu =
# 1e6) and no grad-div term the steady Newton finds no solution on any of these grids; with
# stabilisation.grad_div (nu_gd) it converges in 3-5 steps. docs/fluid.md, "Water-like fluids".
name: fluid_gradient_force
description: water at rest under a gradient body force, a disc cut from the grid
parameters: {k: pi/1.3, mu: 1.0e-3, rho: 1000, nu_gd: 3}
time: {mode: steady, end: 1, step: 1}
bodies:
  - name: fluid
    type: fluid
    grid: {origin: [0, 0], size: [1, 1], cells: [16, 16]}
    fluid: {viscosity: mu, density: rho}
    stabilisation: {grad_div: nu_gd}
    manufactured: {velocity: ["0", "0"], pressure: "sin(k*x)*sin(k*y)"}
    embedded:
      - {name: disc, circle: {centre: [0.47, 0.53], radius: 0.21, segments: 512}}
    boundary_conditions:
      - {side: left, type: velocity}
      - {side: bottom, type: velocity}
      - {side: top, type: velocity}
      - {side: right, type: velocity}
study:
  refinement: {cells: [[16, 16], [32, 32], [64, 64]]}
output: {every: 1}
