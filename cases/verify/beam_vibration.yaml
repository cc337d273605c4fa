# Free vibration of a slender cantilever (L/H = 20, plane stress) started from rest in the
# undeformed shape with the first Euler-Bernoulli mode as initial velocity. Reference: the
# Euler-Bernoulli first period T1 = 2 pi / ((beta L)^2 sqrt(E I / (rho A L^4))), beta L = 1.875104;
# shear deformation and rotary inertia lower the frequency by about 0.15 % at this slenderness.
# The trapezoidal rule (theta = 0.5) conserves energy for linear problems; here the drift of
# kinetic + strain energy over 200 steps is measured.
name: beam_vibration
description: Cantilever free vibration, first period and energy conservation
parameters:
  L: 1.0
  H: 0.05
  E: 1.0e7
  rho: 1000
  bl: 1.8751040687
  sigma: 0.7340955137
  T1: 2*pi/(bl^2*sqrt(E*H^2/(12*rho*L^4)))
  v0: 5.0e-3
curves: {}
time: {mode: dynamic, end: 2.2*T1, step: 2.2*T1/200, theta: 0.5}
bodies:
  - name: beam
    type: solid
    mesh: {rectangle: {origin: [0, -H/2], size: [L, H]}, cells: [160, 8]}
    material: {model: neo_hookean, E: E, nu: 0.3, density: rho}
    kinematics: plane_stress
    initial:
      velocity: ["0", "v0/2*(cosh(bl*x/L) - cos(bl*x/L) - sigma*(sinh(bl*x/L) - sin(bl*x/L)))"]
    boundary_conditions:
      - {boundary: left, type: displacement, value: [0, 0]}
monitors:
  - {name: tip_uy, type: point, body: beam, point: [L, 0], component: y}
  - {name: energy, type: energy, body: beam}
metrics:
  - {name: period, type: period, of: tip_uy}
  - {name: period_rel_err, type: relative_error, of: period, reference: T1}
  - {name: energy_drift, type: relative_drift, of: energy}
output: {every: 10}
