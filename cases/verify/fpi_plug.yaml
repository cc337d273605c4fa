# Flow through a porous plug between two fluid reservoirs (issue 22, verification 3). A channel
# 3 x 1 with slip walls at top and bottom, the plug [1.05, 2.05] x [0, 1] across it (its faces
# off the grid lines of the fluid's 30 x 10 grid), pressure p_in at the left end, 0 at the right.
# The plug's skeleton is held (stiff, its outline fixed), its permeability constant: the flow is
# uniform, the reservoirs' pressure constant, and Darcy's law gives the flux through the plug,
#   q = K p_in / (mu L),  L = 1.
# The fluid imposes eq:w_fpi on the plug's faces (mass balance, pressure balance, Beavers-Joseph);
# the plug takes the fluid's traction on its skeleton and the pressure condition on its fluid phase.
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
    type: poro
    mesh: {rectangle: {origin: [x0, 0], size: [1, 1]}, cells: [10, 10]}
    material:
      E: 1.0e12
      nu: 0.0
      c_tilde: 0
      alpha: 2
      kappa: 1.0e12
      eta: 1.0e3
      porosity: 0.5
      permeability: K
      permeability_model: constant
    fluid: {viscosity: mu, density: 1}
    boundary_conditions:
      - {boundary: outline, type: displacement, value: [0, 0]}
      - {boundary: top, type: fluid_velocity, components: normal, value: [0]}
      - {boundary: bottom, type: fluid_velocity, components: normal, value: [0]}
    sections: [{name: mid, from: [x0 + 0.5, 0], to: [x0 + 0.5, 1]}]
interfaces:
  - {name: faces, type: fpi, between: [fluid.plug, plug.outline]}
monitors:
  - {name: flux, type: leak_rate, body: plug, section: mid}
  - {name: p_left, type: point, body: fluid, quantity: pressure, point: [0.5, 0.5]}
  - {name: p_right, type: point, body: fluid, quantity: pressure, point: [2.5, 0.5]}
metrics:
  - {name: flux_rel_error, type: relative_error, of: flux, reference: K*p_in/mu}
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
