# A manufactured steady solution of the coupled fluid-poro problem (issue 22, verification 1):
# Navier-Stokes above y = yi, the finite-deformation poro layer below, the interface off the fluid
# grid's lines at every refinement (yi = 0.53). With eta = y - yi and k = pi:
#   fluid  psi = sin(kx) (A cos(k eta) + B sin(k eta)),  u = (psi_y, -psi_x),
#          p = -2 mu k^2 B cos(kx) cos(k eta) + eta^2 sin(kx)
#   layer  d = eta^2 (0.02 sin(kx), 0.01 cos(kx) y / yi),  v = (k B sin(kx), -k A cos(kx)) (1 + eta) / phi0,
#          p = eta (cos(kx) + 0.5).
# (d keeps the layer's sides and bottom on the fluid box's.) At the interface d = 0, grad d = 0 and p = 0 (so J = 1, phi = phi0): every condition of
# eq:fpi_dyneq - eq:fpi_bj holds exactly (sigma^F n = sigma^P n = 0, (u - phi v) = 0 on both
# components), and the sources of both fields follow from the expressions. Run it at four
# resolutions: tests/tools/check_fpi_mms.py (the rates of the fluid's and the layer's errors).
name: fpi_mms
description: manufactured coupled fluid-poro solution, convergence rates across an off-grid interface
parameters:
  k: pi
  A: 0.2
  B: 0.3
  mu: 1
  yi: 0.53
  phi0: 0.5
time: {mode: steady, end: 1, step: 1}
bodies:
  - name: fluid
    type: fluid
    grid: {origin: [0, 0], size: [1, 1], cells: [8, 8]}
    fluid: {viscosity: mu, density: 1}
    manufactured:
      velocity: ["sin(k*x)*k*(-A*sin(k*(y - yi)) + B*cos(k*(y - yi)))", "-k*cos(k*x)*(A*cos(k*(y - yi)) + B*sin(k*(y - yi)))"]
      pressure: "-2*mu*k^2*B*cos(k*x)*cos(k*(y - yi)) + (y - yi)^2*sin(k*x)"
    boundary_conditions:
      - {side: left, type: velocity}
      - {side: right, type: velocity}
      - {side: top, type: velocity}
      - {side: bottom, type: velocity}
  - name: layer
    type: poro
    mesh: {rectangle: {origin: [0, 0], size: [1, yi]}, cells: [8, 4]}
    material: {E: 1000, nu: 0.3, c_tilde: 100, alpha: 4, kappa: 5000, eta: 100, porosity: phi0, permeability: 1.0e-3, permeability_model: constant}
    fluid: {viscosity: mu}
    manufactured:
      displacement: ["(y - yi)^2*0.02*sin(k*x)", "(y - yi)^2*0.01*cos(k*x)*y/yi"]
      fluid_velocity: ["k*B*sin(k*x)*(1 + (y - yi))/phi0", "-k*A*cos(k*x)*(1 + (y - yi))/phi0"]
      pressure: "(y - yi)*(cos(k*x) + 0.5)"
    boundary_conditions:
      - {boundary: left, type: displacement, value: ["(y - yi)^2*0.02*sin(k*x)", "(y - yi)^2*0.01*cos(k*x)*y/yi"]}
      - {boundary: right, type: displacement, value: ["(y - yi)^2*0.02*sin(k*x)", "(y - yi)^2*0.01*cos(k*x)*y/yi"]}
      - {boundary: bottom, type: displacement, value: ["(y - yi)^2*0.02*sin(k*x)", "(y - yi)^2*0.01*cos(k*x)*y/yi"]}
      - {boundary: left, type: fluid_pressure, value: ["(y - yi)*(cos(k*x) + 0.5)"]}
      - {boundary: right, type: fluid_pressure, value: ["(y - yi)*(cos(k*x) + 0.5)"]}
      - {boundary: bottom, type: fluid_pressure, value: ["(y - yi)*(cos(k*x) + 0.5)"]}
interfaces:
  - {name: top, type: fpi, between: [fluid.layer, layer.outline]}
coupling:
  participants: [fluid, layer]
  scheme: serial-implicit
  first: layer
  window: 1
  max_iterations: 100
  meshes:
    - {name: layer_outline, owner: layer, interface: top}
  data:
    - {name: layer_displacement, mesh: layer_outline, components: 2, from: layer, to: [fluid], quantity: displacement}
    - {name: layer_velocity, mesh: layer_outline, components: 2, from: layer, to: [fluid], quantity: velocity}
    - {name: layer_seepage, mesh: layer_outline, components: 2, from: layer, to: [fluid], quantity: seepage}
    - {name: layer_permeability, mesh: layer_outline, components: 1, from: layer, to: [fluid], quantity: permeability}
    - {name: layer_force, mesh: layer_outline, components: 2, from: fluid, to: [layer], quantity: force}
    - {name: layer_fluid_force, mesh: layer_outline, components: 2, from: fluid, to: [layer], quantity: fluid_force}
  convergence:
    - {data: layer_seepage, relative: 1.0e-9}
    - {data: layer_fluid_force, absolute: 1.0e-10}
    - {data: layer_displacement, relative: 1.0e-9, absolute: 1.0e-14}
  acceleration: {type: iqn-ils, initial_relaxation: 0.5}
