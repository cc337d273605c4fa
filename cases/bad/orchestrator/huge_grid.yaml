# expect: :[0-9]+:[0-9]+: error: the scene needs about [0-9.]+ GB, more than the [0-9.]+ [GM]B a run may use here \(block: 1000014129 cells
# A grid that cannot fit the machine is refused before it is built, with the numbers.
name: huge_grid
description: Manufactured solution, Neo-Hookean plane strain, 5 uniform refinements
parameters:
  a: 0.06
curves:
  ramp: {expression: t}
time: {mode: static, end: 1, step: 1}
bodies:
  - name: block
    type: solid
    mesh: {rectangle: {origin: [0, 0], size: [1, 1]}, cells: [31623, 31623]}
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
