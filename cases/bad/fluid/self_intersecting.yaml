# A bow-tie: the polygon's edges cross.
name: self_intersecting
time: {mode: steady, end: 1, step: 1}
bodies:
  - name: fluid
    type: fluid
    grid: {origin: [0, 0], size: [1, 1], cells: [8, 8]}
    fluid: {viscosity: 1.0e-3, density: 1}
    embedded:
      - {name: bowtie, polygon: [[0.2, 0.2], [0.8, 0.8], [0.8, 0.2], [0.2, 0.8]]}
    boundary_conditions:
      - {side: left, type: velocity, value: [1, 0]}
      - {side: right, type: do_nothing}
