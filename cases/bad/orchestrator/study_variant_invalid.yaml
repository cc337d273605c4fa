# expect: study variant 'soft' is not a valid case: .*E = -1 is out of range
bodies:
  - name: block
    type: solid
    mesh: {rectangle: {origin: [0, 0], size: [1, 1]}, cells: [2, 2]}
    material: {E: 1.0e6, nu: 0.3}
    boundary_conditions:
      - {boundary: left, type: displacement, value: [0, 0]}
      - {boundary: right, type: traction, value: [1, 0]}
study:
  variants:
    - {name: soft, set: {bodies.block.material.E: -1}}
