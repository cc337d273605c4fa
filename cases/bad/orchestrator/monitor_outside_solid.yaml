# expect: monitor_outside_solid.yaml:14:64: error: monitor 'tip': the point \[1.5, 1\] lies outside body 'block', whose extent is \[0, 1\] x \[0, 1\]
# The same for a solid: its mesh's extent in the reference configuration.
name: monitor_outside_solid
time: {mode: static, end: 1, step: 1}
bodies:
  - name: block
    type: solid
    mesh: {rectangle: {origin: [0, 0], size: [1, 1]}, cells: [2, 2]}
    material: {model: neo_hookean, E: 1.0e6, nu: 0.3}
    boundary_conditions:
      - {boundary: bottom, type: displacement, value: [0, 0]}
      - {boundary: top, type: traction, value: [0, -1000]}
monitors:
  - {name: tip, type: point, body: block, component: y, point: [1.5, 1]}
