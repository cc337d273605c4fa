# expect: the scene needs participant 'contact' \(contact\) but the coupling does not list it
bodies:
  - name: block
    type: solid
    mesh: {rectangle: {origin: [0, 0], size: [1, 1]}, cells: [2, 2]}
    material: {E: 1.0e6, nu: 0.3}
    boundary_conditions:
      - {boundary: left, type: displacement, value: [0, 0]}
      - {boundary: right, type: traction, value: [1, 0]}
  - name: other
    type: solid
    mesh: {rectangle: {origin: [0, 0], size: [1, 1]}, cells: [2, 2]}
    material: {E: 1.0e6, nu: 0.3}
    boundary_conditions:
      - {boundary: left, type: displacement, value: [0, 0]}
      - {boundary: right, type: traction, value: [1, 0]}
interfaces:
  - {name: c, type: contact, between: [block.top, other.bottom]}
coupling:
  participants: [block, other]
  scheme: parallel-implicit
  window: 0.1
  meshes: [{name: m, owner: block}]
  data: [{name: f, mesh: m, from: block, to: [other]}]
  convergence: [{data: f, relative: 1.0e-6}]
