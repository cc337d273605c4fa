# expect: :16:5: error: an at_times metric needs .times: \[t1, t2, ...\].
# An at_times metric needs the times at which it reads its monitor.
name: at_times_without_times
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
  - {name: tips, type: at_times, of: tip}
