# Three membrane patches in a chain A-B-C: parallel-implicit multi-coupling, one controller
# (patch2) accelerating all four exchanged data sets together.
name: membranes3
description: three-participant multi-coupling against the monolithic solution
parameters:
  patch_count: 3
  interface_nodes: 4
  tol: 1.0e-10
time: {end: 1.0}
coupling:
  participants: [patch0, patch1, patch2]
  scheme: multi
  window: 0.25
  max_iterations: 60
  meshes:
    - {name: gamma0, owner: patch0}
    - {name: gamma1, owner: patch1}
  data:
    - {name: d0, mesh: gamma0, from: patch0, to: [patch1]}
    - {name: lambda0, mesh: gamma0, from: patch1, to: [patch0]}
    - {name: d1, mesh: gamma1, from: patch1, to: [patch2]}
    - {name: lambda1, mesh: gamma1, from: patch2, to: [patch1]}
  convergence:
    - {data: d0, relative: tol}
    - {data: lambda0, relative: tol}
    - {data: d1, relative: tol}
    - {data: lambda1, relative: tol}
  acceleration: {type: iqn-ils, initial_relaxation: 0.5, filter: 1.0e-12}
participants:
  patch0: {executable: membrane_participant}
  patch1: {executable: membrane_participant}
  patch2: {executable: membrane_participant}
