# expect: :5:11: error: body 'block': no displacement condition holds it in y: a static run then solves a singular system
# A block held only sideways: nothing holds it in y (said at validation, not by Newton's 5e11).
time: {mode: static, end: 1, step: 1}
bodies:
  - name: block
    type: solid
    mesh: {rectangle: {origin: [0, 0], size: [1, 1]}, cells: [2, 2]}
    material: {model: neo_hookean, E: 1.0e6, nu: 0.3}
    boundary_conditions:
      - {boundary: left, type: displacement, components: x, value: [0]}
      - {boundary: top, type: traction, value: [0, -1000]}
