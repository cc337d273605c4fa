# Bad input (a step too large): a plain-Q1 block at nu = 0.4999 squeezed and sheared by half its
# Young's modulus in one step. The J^(-2 beta) term (beta = 2500) walls off every state that
# compresses a point: the watchdog's full steps run into it, backtracking crawls; the message
# says both were tried and what to change.
name: nearly_incompressible_press
time: {mode: static, end: 1, step: 1, max_cutbacks: 0}
bodies:
  - name: block
    type: solid
    mesh: {rectangle: {origin: [0, 0], size: [1, 1]}, cells: [4, 4]}
    material: {model: neo_hookean, E: 1000, nu: 0.4999}
    boundary_conditions:
      - {boundary: bottom, type: displacement, value: [0, 0]}
      - {boundary: top, type: traction, value: ["500*(x-0.5)", -500]}
