# expect: metric 'p' is computed from 'tipp', which is neither a monitor nor an earlier metric. did you mean 'tip'
bodies:
  - name: block
    type: solid
    mesh: {rectangle: {origin: [0, 0], size: [1, 1]}, cells: [2, 2]}
    material: {E: 1.0e6, nu: 0.3}
    boundary_conditions:
      - {boundary: left, type: displacement, value: [0, 0]}
      - {boundary: right, type: traction, value: [1, 0]}
monitors:
  - {name: tip, type: point, body: block, point: [1, 1]}
metrics:
  - {name: p, type: period, of: tipp}
