# Manufactured large-deformation static solution (displacement gradients up to ~0.3) for the
# paper's Neo-Hookean law in plane strain. The body force -Div P(u) is derived exactly from the
# expressions (second-order automatic differentiation), the exact displacement is prescribed on
# the whole boundary, and L2 / H1 errors are measured with 4x4 Gauss points.
# Q1 should converge at rate 2 in L2 and 1 in H1.
name: solid_mms
description: Manufactured solution, Neo-Hookean plane strain, 5 uniform refinements
parameters:
  a: 0.06
# The boundary values ramp in with t; on coarse meshes the full jump in one step would invert
# boundary cells, and the solver then halves the step automatically (see step_cutbacks).
curves:
  ramp: {expression: t}
time: {mode: static, end: 1, step: 1}
bodies:
  - name: block
    type: solid
    mesh: {rectangle: {origin: [0, 0], size: [1, 1]}, cells: [4, 4]}
    material: {model: neo_hookean, E: 1.0, nu: 0.3}
    kinematics: plane_strain
    manufactured:
      displacement: &exact ["a*sin(pi*y)*(x + x^2)", "a*(sin(pi*x)*cos(0.5*pi*y) + x*y)"]
    boundary_conditions:
      - {boundary: left, type: displacement, value: *exact, curve: ramp}
      - {boundary: right, type: displacement, value: *exact, curve: ramp}
      - {boundary: bottom, type: displacement, value: *exact, curve: ramp}
      - {boundary: top, type: displacement, value: *exact, curve: ramp}
study:
  refinement:
    cells: [[4, 4], [8, 8], [16, 16], [32, 32], [64, 64]]
