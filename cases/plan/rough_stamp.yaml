# expect-participants: stamp=solid_solver,layer=poro_solver,contact=contact_broker
# A stamp on a roughness layer tied to nothing else: solid, poro layer and contact broker.
bodies:
  - name: stamp
    type: solid
    mesh: {rectangle: {origin: [0, 0.1], size: [1, 1]}, cells: [2, 2]}
    material: {E: 1.0e6, nu: 0.3}
    boundary_conditions:
      - {boundary: top, type: displacement, value: [0, 0]}
  - name: layer
    type: poro
    mesh: {rectangle: {origin: [0, 0], size: [1, 0.1]}, cells: [4, 1]}
    material: {E: 0.25e6, nu: 0.0, kappa: 0.8e6, eta: 1.0e3, porosity: 0.5, permeability: 4.6e-10}
    fluid: {viscosity: 1.0e-3}
    boundary_conditions:
      - {boundary: bottom, type: displacement, value: [0, 0]}
interfaces:
  - {name: touch, type: contact, between: [layer.top, stamp.bottom]}
