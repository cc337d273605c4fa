# The force monitor names a body that is not embedded.
name: unknown_embedded
time: {mode: steady, end: 1, step: 1}
bodies:
  - name: fluid
    type: fluid
    grid: {origin: [0, 0], size: [1, 1], cells: [8, 8]}
    fluid: {viscosity: 1, density: 1}
    embedded:
      - {name: cylinder, circle: {centre: [0.5, 0.5], radius: 0.2, segments: 32}}
    boundary_conditions:
      - {side: left, type: velocity, value: [1, 0]}
      - {side: right, type: do_nothing}
monitors:
  - {name: drag, type: force, body: fluid, boundary: cylindre, component: x}
