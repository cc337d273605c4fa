# A block rotated rigidly by 180 degrees about its centre in 12 steps of 15 degrees, its whole
# boundary prescribed: the exact solution is the rotation itself, stress-free, for any Poisson
# ratio. It tests the large-rotation path of a nearly incompressible Neo-Hookean solid (the
# paper's rubber has nu = 0.49): at nu = 0.4999 the volumetric term J^(-2 beta) has beta = 2500,
# and a start from the accepted state with only the boundary moved inverts the cells along it.
# The tangent predictor (docs/solid.md) makes every step start from the rotated state.
name: rigid_rotation
description: rigid rotation by 180 degrees, nearly incompressible Neo-Hooke, plain Q1 and F-bar
parameters:
  nu: 0.4999
  steps: 12
time: {mode: static, end: 1, step: 1/steps}
bodies:
  - name: block
    type: solid
    mesh: {rectangle: {origin: [0, 0], size: [1, 1]}, cells: [4, 4]}
    material: {model: neo_hookean, E: 1000, nu: nu}
    element: q1
    # The rotation at t = 1 (180 degrees): u = -2 (X - centre); its body force is zero.
    manufactured: {displacement: ["-2*(x - 0.5)", "-2*(y - 0.5)"]}
    boundary_conditions:
      - {boundary: left, type: displacement, value: ["cos(pi*t)*(x-0.5) - sin(pi*t)*(y-0.5) + 0.5 - x", "sin(pi*t)*(x-0.5) + cos(pi*t)*(y-0.5) + 0.5 - y"]}
      - {boundary: right, type: displacement, value: ["cos(pi*t)*(x-0.5) - sin(pi*t)*(y-0.5) + 0.5 - x", "sin(pi*t)*(x-0.5) + cos(pi*t)*(y-0.5) + 0.5 - y"]}
      - {boundary: bottom, type: displacement, value: ["cos(pi*t)*(x-0.5) - sin(pi*t)*(y-0.5) + 0.5 - x", "sin(pi*t)*(x-0.5) + cos(pi*t)*(y-0.5) + 0.5 - y"]}
      - {boundary: top, type: displacement, value: ["cos(pi*t)*(x-0.5) - sin(pi*t)*(y-0.5) + 0.5 - x", "sin(pi*t)*(x-0.5) + cos(pi*t)*(y-0.5) + 0.5 - y"]}
monitors:
  - {name: centre_ux, type: point, body: block, point: [0.25, 0.75], component: x}
study:
  variants:
    - {name: q1_0p49, set: {parameters.nu: 0.49}}
    - {name: q1_0p495, set: {parameters.nu: 0.495}}
    - {name: q1_0p499, set: {parameters.nu: 0.499}}
    - {name: fbar_0p49, set: {parameters.nu: 0.49, bodies.block.element: fbar}}
    - {name: fbar_0p495, set: {parameters.nu: 0.495, bodies.block.element: fbar}}
    - {name: fbar_0p499, set: {parameters.nu: 0.499, bodies.block.element: fbar}}
    - {name: fbar_0p4999, set: {bodies.block.element: fbar}}
    # the whole rotation in one step: the prescribed increment is affine (F = -I), and so is the
    # predictor's response to it
    - {name: q1_one_step, set: {parameters.steps: 1}}
