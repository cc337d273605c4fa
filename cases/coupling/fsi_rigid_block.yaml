# The reference of fsi_stiff_block.yaml: the same channel with the block as a rigid embedded body.
name: fsi_rigid_block
description: channel flow past a rigid block (reference of the stiff-block FSI case)
parameters: {H: 0.4, U: 1}
time: {mode: static, step: 0.5, end: 1}
bodies:
  - name: fluid
    type: fluid
    grid: {origin: [0, 0], size: [1.5, H], cells: [60, 16]}
    fluid: {viscosity: 0.01, density: 1}
    embedded:
      - {name: block, polygon: [[0.4113, 0.1537], [0.6113, 0.1537], [0.6113, 0.2537], [0.4113, 0.2537]]}
    boundary_conditions:
      - {side: left, type: velocity, value: ["4*U*y*(H - y)/H^2", 0]}
      - {side: right, type: do_nothing}
monitors:
  - {name: block_fx, type: force, body: fluid, boundary: block, component: x}
  - {name: block_fy, type: force, body: fluid, boundary: block, component: y}
output: {every: 0}
