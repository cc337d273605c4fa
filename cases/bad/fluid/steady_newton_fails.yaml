# A steady solve that cannot converge in the iterations it is given: the hint speaks of load
# steps, not of a time step a steady run does not have.
name: steady_newton_fails
time: {mode: steady, end: 1, step: 1, newton: {max_iterations: 2}}
bodies:
  - name: fluid
    type: fluid
    grid: {origin: [0, 0], size: [1, 1], cells: [8, 8]}
    fluid: {viscosity: 1.0e-3, density: 1}
    boundary_conditions:
      - {side: top, type: velocity, value: [1, 0]}
