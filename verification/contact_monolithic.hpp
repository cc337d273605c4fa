#pragma once
// The monolithic reference of a two-body contact scene: both bodies from the solid library (the
// slave may be a poro layer: then with the pore-pressure offset and the closed facets of wet
// contact, docs/wet-contact.md), the dual mortar constraints of the same contact interface, one semi-smooth Newton (primal-dual
// active set) on displacements and multipliers together, in one process. It solves the same
// discrete equations as the partitioned run (solids, broker, coupling), so the partitioned result
// must converge to it as the coupling tolerance tightens. The Jacobian neglects the change of
// D, M and the normals with the geometry (they are re-evaluated every iteration), so Newton
// converges to the same solution, only not quadratically.
#include <string>
#include <vector>

namespace asperity::contact {

// CASE with two bodies and one contact interface; writes OUT/summary.json,
// OUT/contact_<interface>.csv (the format of the broker) and OUT/contact_monitors.csv (per step). Returns the exit code.
// `windows_csv`: step to the t_end times of a partitioned run's coupling_windows.csv instead of
// the case's steps (empty: the case's). `check_jacobian` > 0: after the first step, compare the
// Jacobian with central differences and fail above that relative error.
int run_monolithic(const std::string& case_path, const std::vector<std::string>& overrides, const std::string& out,
                   const std::string& windows_csv = "", double check_jacobian = 0);

}  // namespace asperity::contact
