# expect: 'plane_strian' is not a valid value .*did you mean 'plane_strain'
bodies:
  - name: block
    type: solid
    kinematics: plane_strian
    mesh: {rectangle: {origin: [0, 0], size: [1, 1]}, cells: [2, 2]}
    material: {E: 1.0e6, nu: 0.3}
    boundary_conditions:
      - {boundary: left, type: displacement, value: [0, 0]}
      - {boundary: right, type: traction, value: [1, 0]}
