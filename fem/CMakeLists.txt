# fem: the shared finite-element core (meshes, Q1, quadrature, dofs, assembly, Newton, output).
add_library(asperity_fem
  assembler.cpp boundary_loads.cpp boundary_values.cpp dof_map.cpp expression.cpp gmsh_reader.cpp interface_mesh.cpp linear_solver.cpp compliance.cpp mesh.cpp newton.cpp
  petsc.cpp quadrature.cpp state_file.cpp structured_mesh.cpp time_curve.cpp xdmf_writer.cpp)
target_include_directories(asperity_fem PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(asperity_fem PUBLIC asperity_base asperity::eigen asperity::petsc
                      PRIVATE asperity::hdf5)
