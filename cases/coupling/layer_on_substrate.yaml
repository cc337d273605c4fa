# The squeezed leakage layer of cases/verify/layer_squeeze.yaml glued onto a stiff substrate (the
# paper's S2: E = 2300 MPa) that is its own solid_solver process: Dirichlet-Neumann across the
# tied interface (the layer takes the substrate's displacement, the substrate the layer's force),
# serial-implicit with IQN-ILS. The substrate barely deforms, so the leak rate must equal the
# standalone layer's (fixed bottom) to its compliance, ~1e-5 relative.
name: layer_on_substrate
description: poro layer tied to a solid substrate, partitioned
parameters:
  L: 0.01
  H: 1.0e-4
  dp: 1.0e4
  levels: 3
time:
  mode: static
  step: 0.25
  end: levels
bodies:
  - name: substrate
    type: solid
    mesh: {rectangle: {origin: [0, -1.0e-3], size: [L, 1.0e-3]}, cells: [100, 2]}
    material: {E: 2.3e9, nu: 0.3}
    boundary_conditions:
      - {boundary: bottom, type: displacement, value: [0, 0]}
  - name: layer
    type: poro
    mesh: {rectangle: {origin: [0, 0], size: [L, H]}, cells: [100, 4]}
    material:
      E: 0.25e6
      nu: 0.0
      c_tilde: 0.25e6
      alpha: 8
      kappa: 0.8e6
      eta: 1.0e3
      porosity: 0.5
      permeability: 4.6e-10
    fluid: {viscosity: 1.0e-3, density: 1000}
    sections: [{name: A-A, from: [0.5*L, 0], to: [0.5*L, H]}]
    boundary_conditions:
      - {boundary: left, type: displacement, components: x, value: [0]}
      - {boundary: right, type: displacement, components: x, value: [0]}
      - {boundary: top, type: traction, value: [0, "-15e3*min(ceil(t), levels)"]}
      - {boundary: top, type: no_outflow}
      - {boundary: bottom, type: fluid_velocity, components: normal, value: [0]}
      - {boundary: left, type: fluid_pressure, value: ["dp*min(2*t, 1)"]}
      - {boundary: right, type: fluid_pressure, value: [0]}
interfaces:
  - {name: glue, type: tied, between: [substrate.top, layer.bottom]}
monitors:
  - {name: leak_rate, type: leak_rate, body: layer, section: A-A}
  - {name: glue_settlement, type: point, body: substrate, point: [0.5*L, 0], component: y, scale: -1}
coupling:
  participants: [substrate, layer]
  scheme: serial-implicit
  first: substrate
  window: 0.25
  max_iterations: 50
  meshes:
    - {name: glue, owner: substrate, interface: glue}
  data:
    - {name: glue_displacement, mesh: glue, components: 2, from: substrate, to: [layer], quantity: displacement}
    - {name: glue_force, mesh: glue, components: 2, from: layer, to: [substrate], quantity: force}
  convergence:
    - {data: glue_displacement, relative: 1.0e-9, absolute: 1.0e-16}
    - {data: glue_force, relative: 1.0e-9}
  acceleration: {type: iqn-ils, initial_relaxation: 0.5, reuse: 4}
