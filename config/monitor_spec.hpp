#pragma once
// What every monitor of a case says whatever field it watches (name, type, quantity, component,
// scale, body), read once for all solvers; each solver's monitors.cpp adds what is its own.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "config/case_file.hpp"

namespace asperity::cfg {

struct MonitorSpec {
  std::string name, type, quantity, component, body;
  double scale = 1;
  int body_index = 0;  // into the bodies given to monitor_specs
  YAML::Node node;     // the monitor's entry, for what the solver reads and its messages
};

// The case's monitors of the bodies named `bodies` (body_index into it). A monitor of another
// body is skipped (another solver of the scene watches it) or, with `unknown_is_error`, fails at
// its line with the bodies there are.
std::vector<MonitorSpec> monitor_specs(const CaseFile& c, const std::vector<std::string>& bodies,
                                       bool unknown_is_error = false);

// The component a monitor names of a vector: x, y or (anything else) its length.
double component_of(const Eigen::Vector2d& v, const std::string& component);

}  // namespace asperity::cfg
