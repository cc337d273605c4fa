# Steady manufactured Navier-Stokes solution on an unbroken (fitted) background grid: a vortex
# field with div u = 0 exactly, Re = rho U L / mu = 26. Velocity on left, bottom and top, the exact
# traction on the right (so the pressure is fixed); forcing derived exactly (docs/fluid.md).
name: fluid_mms_fitted
description: manufactured Navier-Stokes solution on a fitted grid, convergence rates
parameters: {k: pi/1.3}
time: {mode: steady, end: 1, step: 1}
bodies:
  - name: fluid
    type: fluid
    grid: {origin: [0, 0], size: [1, 1], cells: [8, 8]}
    fluid: {viscosity: 0.05, density: 1}
    manufactured:
      velocity: ["sin(k*x)*cos(k*y)", "-cos(k*x)*sin(k*y)"]
      pressure: "0.5*cos(k*x)*cos(k*y)"
    boundary_conditions:
      - {side: left, type: velocity}
      - {side: bottom, type: velocity}
      - {side: top, type: velocity}
      - {side: right, type: traction}
study:
  refinement: {cells: [[8, 8], [16, 16], [32, 32], [64, 64], [128, 128]]}
output: {every: 0}
