# expect-participants: upper=solid_solver,lower=solid_solver,contact=contact_broker
# The same blocks with a contact interface: each block its own solid participant and a contact
# broker; no poro solver (there is no roughness layer).
bodies:
  - name: upper
    type: solid
    mesh: {rectangle: {origin: [0, 1], size: [1, 1]}, cells: [2, 2]}
    material: {E: 1.0e6, nu: 0.3}
    boundary_conditions:
      - {boundary: top, type: displacement, value: [0, 0]}
  - name: lower
    type: solid
    mesh: {rectangle: {origin: [0, 0], size: [1, 1]}, cells: [2, 2]}
    material: {E: 1.0e6, nu: 0.3}
    boundary_conditions:
      - {boundary: bottom, type: displacement, value: [0, 0]}
interfaces:
  - {name: touch, type: contact, between: [lower.top, upper.bottom]}
