# A cylinder oscillating in fluid at rest (Re = rho U D / mu = 12.6 at the peak speed): its
# boundary sweeps across the grid, so cells change between outside, cut and fluid every few
# steps and nodes are newly exposed (they start from the old solution extended). The force
# history must stay smooth: no spikes when nodes are exposed (metric force_roughness).
name: oscillating_cylinder
description: cylinder oscillating in a fluid at rest; exposed nodes; smooth force history
parameters: {A: 0.1, f: 1, r: 0.1}
time: {mode: dynamic, end: 1, step: 0.02}
bodies:
  - name: fluid
    type: fluid
    grid: {origin: [0, 0], size: [2, 1], cells: [64, 32]}
    fluid: {viscosity: 0.01, density: 1}
    embedded:
      - name: cylinder
        circle: {centre: [1, 0.5], radius: r, segments: 256}
        motion: {offset: ["A*(1 - cos(2*pi*f*t))", 0]}  # starts at rest
    boundary_conditions:
      - {side: left, type: do_nothing}
      - {side: right, type: do_nothing}
monitors:
  - {name: drag, type: force, body: fluid, boundary: cylinder, component: x}
  - {name: lift, type: force, body: fluid, boundary: cylinder, component: y}
metrics:
  - {name: force_roughness, type: roughness, of: drag, from: 0.1}  # after the start-up steps
  - {name: drag_amplitude, type: amplitude, of: drag}
output: {every: 5}
