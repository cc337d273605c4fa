# expect: :18:9: error: in expression "rate_tip_momentum \+ 1000" at column 1: unknown name 'rate_tip_momentum'; did you mean 'rate_momentum'
# A max_abs_expression metric names the monitors it combines; a misspelt one is refused at
# validation, where the expression is, not after the run.
name: balance_unknown_monitor
time: {mode: dynamic, end: 1, step: 0.5}
bodies:
  - name: block
    type: solid
    mesh: {rectangle: {origin: [0, 0], size: [1, 1]}, cells: [2, 2]}
    material: {model: neo_hookean, E: 1.0e6, nu: 0.3, density: 1000}
    boundary_conditions:
      - {boundary: bottom, type: displacement, value: [0, 0]}
      - {boundary: top, type: traction, value: [0, -1000]}
monitors:
  - {name: momentum, type: momentum, body: block, component: y}
metrics:
  - {name: balance, type: max_abs_expression,
    of: "rate_tip_momentum + 1000"}
