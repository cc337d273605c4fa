# expect: participant 'patch0' is neither a body nor a known role, so its program is unknown
# Linear toy with a known monolithic solution: a chain of membrane patches joined Dirichlet-
# Neumann along grid columns (coupling_lib/examples/membranes.hpp), one participant process per
# patch (build/bin/membrane_participant). Static per window; loads grow with time.
name: membranes
description: two membrane patches, serial-implicit IQN-ILS against the monolithic solution
parameters:
  patch_count: 2
  interface_nodes: 6
  tol: 1.0e-10
time: {end: 1.0}
coupling:
  participants: [patch0, patch1]
  scheme: serial-implicit
  first: patch0
  window: 0.25
  max_iterations: 60
  meshes:
    - {name: gamma0, owner: patch0}
  data:
    - {name: d0, mesh: gamma0, from: patch0, to: [patch1]}
    - {name: lambda0, mesh: gamma0, from: patch1, to: [patch0]}
  convergence:
    - {data: d0, relative: tol}
    - {data: lambda0, relative: tol}
  acceleration: {type: iqn-ils, initial_relaxation: 0.5, filter: 1.0e-12}
