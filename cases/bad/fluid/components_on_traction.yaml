# A traction side takes only components: normal (tangential is for velocity sides).
name: components_on_traction
time: {mode: steady, end: 1, step: 1}
bodies:
  - name: fluid
    type: fluid
    grid: {origin: [0, 0], size: [1, 1], cells: [8, 8]}
    fluid: {viscosity: 1, density: 1}
    boundary_conditions:
      - {side: left, type: velocity, value: [1, 0]}
      - {side: right, type: traction, components: tangential, value: [0, 0]}
