# expect: :3:27: error: the run would take more than 10000000 time steps
# A time.end typed with too many digits: refused before the step list takes the memory.
time: {mode: static, end: 1.0e+308, step: 1}
bodies:
  - name: block
    type: solid
    mesh: {rectangle: {origin: [0, 0], size: [1, 1]}, cells: [2, 2]}
    material: {model: neo_hookean, E: 1.0e6, nu: 0.3}
    boundary_conditions:
      - {boundary: bottom, type: displacement, value: [0, 0]}
