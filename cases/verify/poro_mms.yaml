# Manufactured stationary solution of the finite-deformation poro layer (strains of a few %, the
# porosity and the Kozeny-Carman permeability vary in space). The sources of all three balance
# laws are derived exactly from the expressions (docs/poro.md); d is prescribed on the boundary,
# the pore pressure weakly (fluid_pressure = exact p), the fluid velocity is free.
name: poro_mms
description: manufactured solution, convergence rates of d, v and p
time: {mode: steady, end: 1, step: 1}
bodies:
  - name: layer
    type: poro
    mesh: {rectangle: {origin: [0, 0], size: [1, 1]}, cells: [8, 8]}
    material: {E: 10, nu: 0.3, c_tilde: 1, alpha: 4, kappa: 50, eta: 1, porosity: 0.4, permeability: 0.1}
    fluid: {viscosity: 1}
    manufactured:
      displacement: ["0.04*sin(pi*x)*(1 + y*y)", "0.03*x*x*sin(pi*y) - 0.02*y"]
      fluid_velocity: ["0.1*x*sin(pi*y)", "-0.1*y*cos(pi*x)"]
      pressure: "cos(pi*x)*sin(pi*y) + 0.5*x*y"
    boundary_conditions:
      - {boundary: bottom, type: displacement, value: ["0.04*sin(pi*x)*(1 + y*y)", "0.03*x*x*sin(pi*y) - 0.02*y"]}
      - {boundary: right, type: displacement, value: ["0.04*sin(pi*x)*(1 + y*y)", "0.03*x*x*sin(pi*y) - 0.02*y"]}
      - {boundary: top, type: displacement, value: ["0.04*sin(pi*x)*(1 + y*y)", "0.03*x*x*sin(pi*y) - 0.02*y"]}
      - {boundary: left, type: displacement, value: ["0.04*sin(pi*x)*(1 + y*y)", "0.03*x*x*sin(pi*y) - 0.02*y"]}
      - {boundary: bottom, type: fluid_pressure, value: ["cos(pi*x)*sin(pi*y) + 0.5*x*y"]}
      - {boundary: right, type: fluid_pressure, value: ["cos(pi*x)*sin(pi*y) + 0.5*x*y"]}
      - {boundary: top, type: fluid_pressure, value: ["cos(pi*x)*sin(pi*y) + 0.5*x*y"]}
      - {boundary: left, type: fluid_pressure, value: ["cos(pi*x)*sin(pi*y) + 0.5*x*y"]}
study:
  refinement: {cells: [[8, 8], [16, 16], [32, 32], [64, 64]]}
output: {every: 0}
