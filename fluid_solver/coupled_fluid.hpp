#pragma once
// `fluid_solver CASE --participant NAME`: the fluid as a coupling participant. It receives the
// wetted boundaries of the solids (their interface meshes, displacements and velocities), cuts its
// grid with them, imposes their velocity by Nitsche, and returns the consistent nodal forces.
#include <string>
#include <vector>

namespace asperity::fluid {

int run_coupled_fluid(const std::string& case_path, const std::vector<std::string>& overrides,
                      const std::string& name, const std::string& report);

}  // namespace asperity::fluid
