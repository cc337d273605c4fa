# Channel flow past a very stiff elastic block (E = 1e9 Pa) held at its two lower corners: the
# fluid (fluid_solver, CutFEM) and the block (solid_solver) are separate processes, coupled
# Dirichlet-Neumann on the block's outline (the fluid takes its displacement and velocity, the
# block the fluid's consistent nodal forces), serial-implicit with IQN-ILS. The block hardly
# deforms, so the drag must equal the rigid block's of cases/coupling/fsi_rigid_block.yaml.
name: fsi_stiff_block
description: stiff elastic block in a channel, partitioned FSI against the rigid block
parameters: {H: 0.4, U: 1}
time:
  mode: static
  step: 0.5
  end: 1
  # The block is so stiff (displacements ~1e-10 m) that its residual bottoms out at ~1e-8 N of
  # round-off; 1e-7 N is 2e-7 of the fluid force on it.
  newton: {atol: 1.0e-7}
bodies:
  - name: fluid
    type: fluid
    grid: {origin: [0, 0], size: [1.5, H], cells: [60, 16]}
    fluid: {viscosity: 0.01, density: 1}
    boundary_conditions:
      - {side: left, type: velocity, value: ["4*U*y*(H - y)/H^2", 0]}
      - {side: right, type: do_nothing}
  - name: block
    type: solid
    mesh: {rectangle: {origin: [0.4113, 0.1537], size: [0.2, 0.1]}, cells: [10, 5]}  # off the grid lines
    material: {E: 1.0e9, nu: 0.3, density: 1000}
    boundary_conditions:
      - {boundary: bottom_left, type: displacement, value: [0, 0]}
      - {boundary: bottom_right, type: displacement, components: y, value: [0]}
interfaces:
  - {name: wet, type: fsi, between: [fluid.block, block.outline]}
coupling:
  participants: [fluid, block]
  scheme: serial-implicit
  first: fluid
  window: 0.5
  max_iterations: 30
  meshes:
    - {name: wet, owner: block, interface: wet}
  data:
    - {name: wet_displacement, mesh: wet, components: 2, from: block, to: [fluid], quantity: displacement}
    - {name: wet_velocity, mesh: wet, components: 2, from: block, to: [fluid], quantity: velocity}
    - {name: wet_force, mesh: wet, components: 2, from: fluid, to: [block], quantity: force}
  convergence:
    - {data: wet_displacement, relative: 1.0e-8, absolute: 1.0e-16}
    - {data: wet_force, relative: 1.0e-8}
  acceleration: {type: iqn-ils, initial_relaxation: 0.5}
