# expect-participants: stamp=solid_solver,layer=poro_solver,contact=contact_broker
# A stamp on a roughness layer tied to nothing else: solid, poro layer and contact broker.
bodies:
  - name: stamp
    type: solid
    mesh: {rectangle: {origin: [0, 0.1], size: [1, 1]}, cells: [2, 2]}
    material: {E: 1.0e6, nu: 0.3}
  - name: layer
    type: poro
    mesh: {rectangle: {origin: [0, 0], size: [1, 0.1]}, cells: [4, 1]}
interfaces:
  - {name: touch, type: contact, between: [layer.top, stamp.bottom]}
