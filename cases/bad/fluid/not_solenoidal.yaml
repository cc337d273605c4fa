# A manufactured velocity with div u = 2 (the forcing of the momentum equation assumes div u = 0).
name: not_solenoidal
time: {mode: steady, end: 1, step: 1}
bodies:
  - name: fluid
    type: fluid
    grid: {origin: [0, 0], size: [1, 1], cells: [8, 8]}
    fluid: {viscosity: 1, density: 1}
    manufactured: {velocity: ["x", "y"], pressure: "0"}
    boundary_conditions:
      - {side: right, type: traction}
