# expect: body 'block' has no boundary 'topp'. did you mean 'top'
bodies:
  - name: block
    type: solid
    mesh: {rectangle: {origin: [0, 0], size: [1, 1]}, cells: [2, 2]}
    material: {E: 1.0e6, nu: 0.3}
    boundary_conditions:
      - {boundary: left, type: displacement, value: [0, 0]}
      - {boundary: right, type: traction, value: [1, 0]}
interfaces:
  - {name: c, type: contact, between: [block.topp, block.bottom]}
