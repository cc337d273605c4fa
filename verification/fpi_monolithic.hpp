#pragma once
// The monolithic reference of a fluid-poro scene (issue 22, item 4): the CutFEM fluid and the
// poroelastic layer from their physics libraries, the fpi interface data passed in process
// (the layer's seepage and permeability to the fluid's Nitsche terms, the fluid's mixture and
// pore-fluid tractions to the layer), and one Newton over all unknowns of both fields together.
// The Jacobian's diagonal blocks are the fields' own tangents; the coupling blocks are finite
// differences of one field's residual in the other's unknowns (only the columns that move the
// interface data). No coupling library, no acceleration, no convergence test on exchanged data:
// the partitioned fixed point must equal this solution to the coupling tolerance.
//
// Scope: one fluid, one poro layer, one fpi interface, a layer whose skeleton does not move (the
// cut geometry stays fixed; a layer that moves is refused with the size of its motion).
#include <string>
#include <vector>

namespace asperity::fpi {

// Writes OUT/summary.json: every monitor of the case this reference can evaluate (fluid point
// velocity or pressure, the layer's leak rate), the Newton history per step and, with
// `check_jacobian`, the combined Jacobian of the first iteration against finite differences of
// both residuals in every unknown (per block: largest difference / largest entry). Returns the
// exit code.
int run_monolithic(const std::string& case_path, const std::vector<std::string>& overrides, const std::string& out,
                   bool check_jacobian = false);

}  // namespace asperity::fpi
