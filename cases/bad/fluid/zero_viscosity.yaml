# Inviscid fluid: not supported (the viscous and Nitsche terms scale with mu).
name: zero_viscosity
time: {mode: steady, end: 1, step: 1}
bodies:
  - name: fluid
    type: fluid
    grid: {origin: [0, 0], size: [1, 1], cells: [8, 8]}
    fluid: {viscosity: 0, density: 1}
