# The plate moves 0.05 per step on cells of 0.025: more than one cell per step.
name: too_fast
time: {mode: static, end: 0.5, step: 0.1}
bodies:
  - name: fluid
    type: fluid
    grid: {origin: [0, 0], size: [1, 1], cells: [40, 40]}
    fluid: {viscosity: 1.0e-3, density: 1}
    embedded:
      - name: plate
        polygon: [[0.3, 0.6], [0.7, 0.6], [0.7, 0.7], [0.3, 0.7]]
        motion: {offset: [0, "-0.5*t"]}
    boundary_conditions:
      - {side: top, type: do_nothing}
