# The cylinder reaches past the top of the box.
name: body_outside
time: {mode: steady, end: 1, step: 1}
bodies:
  - name: fluid
    type: fluid
    grid: {origin: [0, 0], size: [1, 0.4], cells: [20, 8]}
    fluid: {viscosity: 1.0e-3, density: 1}
    embedded:
      - {name: cylinder, circle: {centre: [0.5, 0.35], radius: 0.1}}
    boundary_conditions:
      - {side: left, type: velocity, value: [1, 0]}
      - {side: right, type: do_nothing}
