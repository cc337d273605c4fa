# Cook's membrane: a tapered panel clamped on the left, sheared by a total vertical force on the
# right edge. Plane stress, small-load linear limit, E = 1, nu = 1/3, total load 1.
# The published converged value 23.96 (Cook 1989; Simo & Rifai 1990; FinEtools' convutip 23.97)
# is the vertical displacement at the midpoint of the loaded edge, (48, 52): plain Q4 gives 23.43
# there on 16x16 and 23.82 on 32x32, and Richardson extrapolation of our 32/64 values gives 23.965.
# The top-right corner (48, 60) moves more (25.04 on 64x64); it is reported as corner_uy.
# The load is small (1e-5) so the hyperelastic response is the linear one; the monitors divide
# by the load to report displacement per unit load.
name: cook_membrane
description: Cook's membrane, plane stress convergence and near-incompressible locking study
parameters:
  load: 1.0e-5
time: {mode: static, end: 1, step: 1}
bodies:
  - name: membrane
    type: solid
    mesh:
      quadrilateral: [[0, 0], [48, 44], [48, 60], [0, 44]]
      cells: [64, 64]
    material: {model: neo_hookean, E: 1, nu: 0.3333333333333333}
    kinematics: plane_stress
    boundary_conditions:
      - {boundary: left, type: displacement, components: all, value: [0, 0]}
      - {boundary: right, type: force, value: [0, load]}
monitors:
  - {name: tip_uy, type: point, body: membrane, point: [48, 52], component: y, scale: 1/load}
  - {name: corner_uy, type: point, body: membrane, point: [48, 60], component: y, scale: 1/load}
metrics:
  - {name: tip_uy_rel_err, type: relative_error, of: tip_uy, reference: 23.96}
study:
  variants:
    # plane stress convergence of plain Q1
    - {name: ps8, set: {bodies.membrane.mesh.cells: [8, 8]}}
    - {name: ps16, set: {bodies.membrane.mesh.cells: [16, 16]}}
    - {name: ps32, set: {bodies.membrane.mesh.cells: [32, 32]}}
    # the same 16x16 mesh read from a Gmsh file (cases/meshes/cook16.geo): must agree with ps16
    - {name: gmsh16, set: {bodies.membrane.mesh: {file: ../meshes/cook16.msh}}}
    # plane strain, nearly incompressible: F-bar against plain Q1
    - name: fbar16
      set: {bodies.membrane.kinematics: plane_strain, bodies.membrane.material.nu: 0.4999,
            bodies.membrane.element: fbar, bodies.membrane.mesh.cells: [16, 16]}
    - name: fbar64
      set: {bodies.membrane.kinematics: plane_strain, bodies.membrane.material.nu: 0.4999,
            bodies.membrane.element: fbar, bodies.membrane.mesh.cells: [64, 64]}
    - name: q1locked16
      set: {bodies.membrane.kinematics: plane_strain, bodies.membrane.material.nu: 0.4999,
            bodies.membrane.mesh.cells: [16, 16]}
