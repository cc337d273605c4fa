# The x segments end at 0.9, the box at 1.
name: segments_short
time: {mode: steady, end: 1, step: 1}
bodies:
  - name: fluid
    type: fluid
    grid:
      origin: [0, 0]
      size: [1, 1]
      x: [{to: 0.5, cells: 4}, {to: 0.9, cells: 4}]
      y: [{to: 1, cells: 8}]
    fluid: {viscosity: 1, density: 1}
