# Bad input: a prescribed compression far beyond what one step can take inverts elements during
# the solve; the step cannot be completed even after halving it twice.
curves:
  ramp: {expression: t}
bodies:
  - name: plate
    type: solid
    mesh: {rectangle: {origin: [0, 0], size: [1, 1]}, cells: [4, 4]}
    material: {E: 1.0, nu: 0.3}
    boundary_conditions:
      - {boundary: left, type: displacement, value: [0, 0]}
      - {boundary: right, type: displacement, value: [-3, 0], curve: ramp}
time: {max_cutbacks: 2}
