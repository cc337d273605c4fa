#pragma once
// poro_solver as a coupling participant: one poro layer of the case plays the participant named
// like it. Its coupling meshes are its sides of the case's interfaces. It reads nodal forces on
// the skeleton (quantity force; several data sets, e.g. fluid traction and contact, add up) and
// on the fluid phase (fluid_force), prescribed skeleton displacements (displacement: tied to a
// solid), and per-node contact flags (active: the no-outflow terms of eq:w_contact_f apply). It
// writes positions, displacements and velocities of the skeleton, seepage phi (v - v_s), porosity,
// permeability, pore pressure, and the force it exerts on a tied neighbour (force).
#include <string>
#include <vector>

namespace asperity::poro {

// Returns the exit code. `report` receives iterations per window, times and the layer's metrics.
int run_coupled_layer(const std::string& case_path, const std::vector<std::string>& overrides,
                      const std::string& name, const std::string& report);

}  // namespace asperity::poro
