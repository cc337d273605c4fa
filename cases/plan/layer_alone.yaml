# expect-participants: poro_solver=poro_solver
# A roughness layer alone: its solver runs uncoupled, nothing else is started.
bodies:
  - name: layer
    type: poro
    mesh: {rectangle: {origin: [0, 0], size: [1, 0.1]}, cells: [4, 1]}
