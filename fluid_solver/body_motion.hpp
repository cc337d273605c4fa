#pragma once
// How far the embedded bodies move in a step, in cells of the grid where they move. A boundary
// may cross at most one cell per step: otherwise cells change from outside to fluid without ever
// being cut.
#include <string>
#include <vector>

#include "fluid_solver/cut_geometry.hpp"
#include "fluid_solver/fluid_setup.hpp"

namespace asperity::fluid {

// "" when every body moves at most one cell from t to t_new; the message when one moves more but
// at most `limit_cells` (a coupling iterate may overshoot: solved, but no window ends on it);
// throws StepTooLargeError beyond that.
std::string body_motion(const cut::BackgroundGrid& g, const std::vector<EmbeddedBody>& bodies, double t, double t_new,
                        double limit_cells);

}  // namespace asperity::fluid
