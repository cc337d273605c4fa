# Bad input: an fpi interface against a solid body (a solid boundary wetted by the fluid is fsi).
name: fpi_plug
description: porous plug between two reservoirs, flux against Darcy's law
parameters:
  p_in: 1.0
  K: 1.0e-6
  mu: 1.0e-3
  x0: 1.05
time: {mode: steady, end: 1, step: 1}
bodies:
  - name: fluid
    type: fluid
    grid: {origin: [0, 0], size: [3, 1], cells: [30, 10]}
    fluid: {viscosity: mu, density: 1}
    boundary_conditions:
      - {side: left, type: traction, value: [p_in, 0]}
      - {side: right, type: traction, value: [0, 0]}
      - {side: bottom, type: velocity, components: normal}
      - {side: top, type: velocity, components: normal}
  - name: plug
    type: solid
    mesh: {rectangle: {origin: [x0, 0], size: [1, 1]}, cells: [10, 10]}
    material: {E: 1.0e12, nu: 0.3}
    boundary_conditions:
      - {boundary: outline, type: displacement, value: [0, 0]}
interfaces:
  - {name: faces, type: fpi, between: [fluid.plug, plug.outline]}
monitors:
  - {name: p_left, type: point, body: fluid, quantity: pressure, point: [0.5, 0.5]}
  - {name: p_right, type: point, body: fluid, quantity: pressure, point: [2.5, 0.5]}
coupling:
  participants: [fluid, plug]
  scheme: serial-implicit
  first: fluid
  window: 1
  max_iterations: 60
  meshes:
    - {name: plug_outline, owner: plug, interface: faces}
  data:
    - {name: plug_displacement, mesh: plug_outline, components: 2, from: plug, to: [fluid], quantity: displacement}
    - {name: plug_velocity, mesh: plug_outline, components: 2, from: plug, to: [fluid], quantity: velocity}
    - {name: plug_seepage, mesh: plug_outline, components: 2, from: plug, to: [fluid], quantity: seepage}
    - {name: plug_permeability, mesh: plug_outline, components: 1, from: plug, to: [fluid], quantity: permeability}
    - {name: plug_force, mesh: plug_outline, components: 2, from: fluid, to: [plug], quantity: force}
    - {name: plug_fluid_force, mesh: plug_outline, components: 2, from: fluid, to: [plug], quantity: fluid_force}
  convergence:
    - {data: plug_seepage, relative: 1.0e-8}
    - {data: plug_fluid_force, relative: 1.0e-8}
  acceleration: {type: iqn-ils, initial_relaxation: 0.5}
