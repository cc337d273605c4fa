# expect: :5:11: error: body 'block': no displacement condition holds it in x nor in y
# A block with loads only.
time: {mode: static, end: 1, step: 1}
bodies:
  - name: block
    type: solid
    mesh: {rectangle: {origin: [0, 0], size: [1, 1]}, cells: [2, 2]}
    material: {model: neo_hookean, E: 1.0e6, nu: 0.3}
    boundary_conditions:
      - {boundary: top, type: traction, value: [0, -1000]}
