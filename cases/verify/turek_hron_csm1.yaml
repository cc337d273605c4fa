# Turek & Hron 2006, CSM1/CSM2: the FSI benchmark's flag alone, clamped on its left end and bent
# by gravity g = 2 (a body force rho_s g per reference volume), St. Venant-Kirchhoff, plane strain,
# static, the whole load in one Newton solve. Reference tip displacements at A = (0.6, 0.2):
# CSM1 (mu_s = 0.5e6): ux_A = -7.187e-3, uy_A = -6.6429e-2 (three times the thickness: large
# rotations); CSM2 (mu_s = 2e6): ux_A = -4.690e-4, uy_A = -1.6970e-2.
# The flag's left end is the straight chord x = x0 of the cylinder (the benchmark clamps on the
# arc; the sliver in between is at most 1 mm long). r scales the mesh (140 r x 8 r Q1 cells).
name: turek_hron_csm1
description: Turek-Hron CSM1 (and CSM2 as a variant), SVK flag under gravity, one load step
parameters: {x0: 0.248989794855663, r: 2, g: 2}
time: {mode: static, step: 1, end: 1}
bodies:
  - name: flag
    type: solid
    mesh: {rectangle: {origin: [x0, 0.19], size: [0.6 - x0, 0.02]}, cells: [140*r, 8*r]}
    material: {model: saint_venant_kirchhoff, E: 1.4e6, nu: 0.4, density: 1000}
    body_force: {value: [0, -1000*g]}
    boundary_conditions:
      - {boundary: left, type: displacement, value: [0, 0]}
monitors:
  - {name: ux_A, type: point, body: flag, point: [0.6, 0.2], component: x}
  - {name: uy_A, type: point, body: flag, point: [0.6, 0.2], component: y}
metrics:
  - {name: ux_A_rel_error, type: relative_error, of: ux_A, reference: -7.187e-3}
  - {name: uy_A_rel_error, type: relative_error, of: uy_A, reference: -6.6429e-2}
study:
  variants:
    - {name: r1, set: {parameters.r: 1}}
    - {name: r4, set: {parameters.r: 4}}
    - {name: csm2, set: {bodies.flag.material.E: 5.6e6}}
