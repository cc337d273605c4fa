#pragma once
// The contact broker participant: for every contact interface of the case it reads the current
// positions of both surfaces (slave = first side, master = second side) and its normal
// multipliers lambda, computes the dual mortar coupling and weighted gaps, applies the
// complementarity update of eq:w_KKT,
//     lambda <- f_n + max(0, lambda - f_n - c_n g),
// and writes lambda back (it reads its own multipliers: the coupling accelerates them with the
// rest) and the consistent nodal contact forces of both bodies. When the active set changes it
// tells the accelerator, which drops the secants spanning the change.
#include <string>
#include <vector>

namespace asperity::contact {

int run_broker(const std::string& case_path, const std::vector<std::string>& overrides,
               const std::string& name, const std::string& report);

}  // namespace asperity::contact
