# Bad input: the mesh file does not exist.
bodies:
  - name: plate
    type: solid
    mesh: {file: no_such_mesh.msh}
    material: {E: 1.0e6, nu: 0.3}
