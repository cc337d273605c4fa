# Turek & Hron 2006, FSI1 (steady): an elastic St. Venant-Kirchhoff flag attached behind a rigid
# cylinder in channel flow, mean inflow 0.2 (Re = 20). The cylinder is a rigid embedded body of the
# fluid; the flag is its own solid_solver process whose outline cuts the fluid grid (its left edge
# lies inside the cylinder). Quasi-static: one window solves the steady coupled problem.
# Reference: ux_A = 2.27e-5, uy_A = 8.209e-4 at the tip A = (0.6, 0.2); drag 14.295, lift 0.7638
# (cylinder + flag).
name: turek_hron_fsi1
description: Turek-Hron FSI1, CutFEM fluid + SVK flag, partitioned
parameters: {H: 0.41, Ubar: 0.2, x0: 0.248989794855663, r: 1}  # r: grid resolution factor
time:
  mode: static
  step: 1
  end: 1
  newton: {atol: 1.0e-9}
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
    boundary_conditions:
      - {side: left, type: velocity, value: ["1.5*Ubar*4*y*(H - y)/H^2", 0]}
      - {side: right, type: do_nothing}
  - name: flag
    type: solid
    mesh: {rectangle: {origin: [x0, 0.19], size: [0.6 - x0, 0.02]}, cells: [280*r, 16*r]}
    material: {model: saint_venant_kirchhoff, E: 1.4e6, nu: 0.4, density: 1000}
    boundary_conditions:
      - {boundary: left, type: displacement, value: [0, 0]}
interfaces:
  - {name: wet, type: fsi, between: [fluid.flag, flag.outline]}
monitors:
  - {name: ux_A, type: point, body: flag, point: [0.6, 0.2], component: x}
  - {name: uy_A, type: point, body: flag, point: [0.6, 0.2], component: y}
  - {name: cylinder_drag, type: force, body: fluid, boundary: cylinder, component: x}
  - {name: cylinder_lift, type: force, body: fluid, boundary: cylinder, component: y}
  - {name: flag_drag, type: force, body: fluid, boundary: flag, component: x}
  - {name: flag_lift, type: force, body: fluid, boundary: flag, component: y}
metrics:
  - {name: drag, type: expression, of: cylinder_drag + flag_drag}
  - {name: lift, type: expression, of: cylinder_lift + flag_lift}
  - {name: ux_A_rel_error, type: relative_error, of: ux_A, reference: 2.27e-5}
  - {name: uy_A_rel_error, type: relative_error, of: uy_A, reference: 8.209e-4}
  - {name: drag_rel_error, type: relative_error, of: drag, reference: 14.295}
  - {name: lift_rel_error, type: relative_error, of: lift, reference: 0.7638}
coupling:
  participants: [fluid, flag]
  scheme: serial-implicit
  first: fluid
  window: 1
  max_iterations: 40
  meshes:
    - {name: wet, owner: flag, interface: wet}
  data:
    - {name: wet_displacement, mesh: wet, components: 2, from: flag, to: [fluid], quantity: displacement}
    - {name: wet_velocity, mesh: wet, components: 2, from: flag, to: [fluid], quantity: velocity}
    - {name: wet_force, mesh: wet, components: 2, from: fluid, to: [flag], quantity: force}
  convergence:
    - {data: wet_displacement, relative: 1.0e-6}
    - {data: wet_force, relative: 1.0e-6}
  acceleration: {type: iqn-ils, initial_relaxation: 0.5}
