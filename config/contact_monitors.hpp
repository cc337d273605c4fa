#pragma once
// What the contact broker monitors per contact interface, as "<interface>_<name>" (case files
// may derive metrics from them): total normal force, peak multiplier, active nodes and the
// width they span, the spread of the active multipliers (a patch test's uniformity), the mean
// pore-pressure offset f_n over the active nodes, and the force of lambda - f_n.
#include <string>
#include <vector>

namespace asperity::cfg {

inline const std::vector<std::string>& contact_monitor_names() {
  static const std::vector<std::string> names = {"force",           "peak_pressure", "active_nodes",   "active_width",
                                                 "pressure_spread", "pore_offset",   "effective_force"};
  return names;
}

}  // namespace asperity::cfg
