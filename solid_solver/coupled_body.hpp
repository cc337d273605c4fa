#pragma once
// solid_solver as a coupling participant: one solid body of the case plays the participant named
// like it. Its coupling meshes are its sides of the case's interfaces; it reads forces (applied
// as nodal loads) or displacements (prescribed, Dirichlet side), and writes displacements,
// positions, velocities, or the forces it exerts on its neighbour (Dirichlet side).
#include <string>
#include <vector>

namespace asperity::solid {

// Returns the exit code. `report` receives iterations per window, times and the body's metrics.
int run_coupled_body(const std::string& case_path, const std::vector<std::string>& overrides,
                     const std::string& name, const std::string& report);

}  // namespace asperity::solid
