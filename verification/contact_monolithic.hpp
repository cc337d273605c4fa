#pragma once
// The monolithic reference of a two-body contact scene: both bodies from the solid library, the
// dual mortar constraints of the same contact interface, one semi-smooth Newton (primal-dual
// active set) on displacements and multipliers together, in one process. It solves the same
// discrete equations as the partitioned run (solids, broker, coupling), so the partitioned result
// must converge to it as the coupling tolerance tightens. The Jacobian neglects the change of
// D, M and the normals with the geometry (they are re-evaluated every iteration), so Newton
// converges to the same solution, only not quadratically.
#include <string>
#include <vector>

namespace asperity::contact {

// CASE with two solid bodies and one contact interface; writes OUT/summary.json and
// OUT/contact_<interface>.csv (the format of the broker). Returns the exit code.
int run_monolithic(const std::string& case_path, const std::vector<std::string>& overrides, const std::string& out);

}  // namespace asperity::contact
