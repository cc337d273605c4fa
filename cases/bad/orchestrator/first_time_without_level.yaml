# expect: :16:5: error: a first_time metric needs one of .below: LEVEL. or .above: LEVEL.
# A first_time metric needs the level its monitor falls below or rises above.
name: first_time_without_level
time: {mode: static, end: 1, step: 0.5}
bodies:
  - name: block
    type: solid
    mesh: {rectangle: {origin: [0, 0], size: [1, 1]}, cells: [2, 2]}
    material: {model: neo_hookean, E: 1.0e6, nu: 0.3}
    boundary_conditions:
      - {boundary: bottom, type: displacement, value: [0, 0]}
      - {boundary: top, type: traction, value: [0, -1000]}
monitors:
  - {name: tip, type: point, body: block, point: [1, 1], component: y}
metrics:
  - {name: sags, type: first_time, of: tip}
