# A block held at one corner only: free to rotate. Validation sees both directions held; the
# solve sees the singular stiffness and says which body to hold better.
name: rot_free
time: {mode: static, end: 1, step: 1}
bodies:
  - name: block
    type: solid
    mesh: {rectangle: {origin: [0, 0], size: [1, 1]}, cells: [4, 4]}
    material: {model: neo_hookean, E: 1.0e6, nu: 0.3}
    boundary_conditions:
      - {boundary: bottom_left, type: displacement, value: [0, 0]}
      - {boundary: top, type: traction, value: [1000, 0]}
