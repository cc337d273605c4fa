# expect: cells_not_integer.yaml:9:63: error: .*cells\[0\] must be an integer, got 8\*r = 10.4
# A cell count that is an expression must come out whole; the message shows the value and the line.
name: cells_not_integer
parameters: {r: 1.3}
time: {mode: static, end: 1, step: 1}
bodies:
  - name: block
    type: solid
    mesh: {rectangle: {origin: [0, 0], size: [1, 1]}, cells: [8*r, 8]}
    material: {model: neo_hookean, E: 1.0e6, nu: 0.3}
    boundary_conditions:
      - {boundary: bottom, type: displacement, value: [0, 0]}
