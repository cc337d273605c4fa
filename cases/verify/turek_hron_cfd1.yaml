# Turek & Hron 2006, CFD1: the FSI benchmark's geometry with a rigid flag, steady flow at mean
# inflow 0.2 (Re = 20). Cylinder and flag are cut from the same Cartesian grid as in
# turek_hron_fsi1.yaml (the flag's polygon starts inside the cylinder). Reference (cylinder +
# flag): drag 14.29, lift 1.119. The fluid half of FSI1's error budget: the flag's lift here is
# what FSI1's tip deflection answers to.
name: turek_hron_cfd1
description: Turek-Hron CFD1, rigid cylinder and flag cut from the grid, steady Re = 20
parameters: {H: 0.41, Ubar: 0.2, r: 2}  # r: grid resolution factor (h = 0.00625 / r near the body)
time: {mode: steady, end: 1, step: 1}
bodies:
  - name: fluid
    type: fluid
    grid:
      origin: [0, 0]
      size: [2.5, H]
      x:
        - {to: 0.1, cells: 10*r, grading: 0.25}
        - {to: 0.7, cells: 96*r}
        - {to: 2.5, cells: 80*r, grading: 8}
      y:
        - {to: 0.1, cells: 10*r, grading: 0.25}
        - {to: 0.3, cells: 32*r}
        - {to: H, cells: 10*r, grading: 4}
    fluid: {viscosity: 1.0, density: 1000}
    embedded:
      - {name: cylinder, circle: {centre: [0.2, 0.2], radius: 0.05, segments: 512}}
      - {name: flag, polygon: [[0.23, 0.19], [0.6, 0.19], [0.6, 0.21], [0.23, 0.21]]}
    boundary_conditions:
      - {side: left, type: velocity, value: ["1.5*Ubar*4*y*(H - y)/H^2", 0]}
      - {side: right, type: do_nothing}
monitors:
  - {name: cylinder_drag, type: force, body: fluid, boundary: cylinder, component: x}
  - {name: cylinder_lift, type: force, body: fluid, boundary: cylinder, component: y}
  - {name: flag_drag, type: force, body: fluid, boundary: flag, component: x}
  - {name: flag_lift, type: force, body: fluid, boundary: flag, component: y}
metrics:
  - {name: drag, type: expression, of: cylinder_drag + flag_drag}
  - {name: lift, type: expression, of: cylinder_lift + flag_lift}
  - {name: drag_rel_error, type: relative_error, of: drag, reference: 14.29}
  - {name: lift_rel_error, type: relative_error, of: lift, reference: 1.119}
output: {every: 0}
