# The 1D elastic tube (Degroote et al. 2009; preCICE tutorial elastic-tube-1d) with exactly the
# published parameters: length 10, 100 cells, A0 = 1 (r0 = 1/sqrt(pi)), E = 10000, rho = 1,
# c^2 = E / (2 r0), tube law A = A0 (p0 - 2c^2)^2 / (p - 2c^2)^2, p0 = 0, inlet velocity
# 10 + 3 sin(10 pi t) at the new time level, non-reflecting outlet at p = 0, initial velocity 10;
# window = step = 0.01 to t = 1; serial-implicit with the fluid first; converged when the relative
# change of both pressure and cross-section is below 1e-5; at most 40 iterations.
# Run it: ./asperity run cases/coupling/elastic_tube.yaml (the orchestrator starts both).
name: elastic_tube
description: 1D elastic tube, strongly coupled
parameters:
  cells: 100
  length: 10
  E: 10000
  u0: 10
  amplitude: 3
  frequency: 5
time: {end: 1.0}
coupling:
  participants: [fluid, solid]
  scheme: serial-implicit
  first: fluid
  window: 0.01
  max_iterations: 40
  meshes:
    - {name: tube, owner: solid, dim: 1}
  data:
    - {name: pressure, mesh: tube, from: fluid, to: [solid]}
    - {name: area, mesh: tube, from: solid, to: [fluid]}
  convergence:
    - {data: pressure, relative: 1.0e-5}
    - {data: area, relative: 1.0e-5}
  acceleration: {type: iqn-ils, initial_relaxation: 0.1, reuse: 8, filter: 1.0e-4}
participants:
  fluid: {executable: tube_participant}
  solid: {executable: tube_participant}
