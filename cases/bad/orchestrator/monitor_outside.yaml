# expect: monitor_outside.yaml:15:72: error: monitor 'p_far': the point \[10, 10\] lies outside body 'fluid', whose extent is \[0, 2.2\] x \[0, 0.41\]
# A point monitor outside its body would report the nearest node's value as if it were valid.
name: monitor_outside
time: {mode: steady, end: 1, step: 1}
bodies:
  - name: fluid
    type: fluid
    grid: {origin: [0, 0], size: [2.2, 0.41], cells: [22, 4]}
    fluid: {viscosity: 1.0e-3, density: 1}
    boundary_conditions:
      - {side: left, type: velocity, value: [1, 0]}
      - {side: right, type: do_nothing}
monitors:
  - {name: p_near, type: point, body: fluid, quantity: pressure, point: [1, 0.2]}
  - {name: p_far, type: point, body: fluid, quantity: pressure, point: [10, 10]}
