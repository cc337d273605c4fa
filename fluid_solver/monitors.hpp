#pragma once
// The fluid's monitors (force on an embedded body, point value, pressure difference), shared by
// the standalone and the coupled driver.
#include <string>
#include <vector>

#include "config/case_file.hpp"
#include "config/monitor_spec.hpp"
#include "fluid_solver/fluid_field.hpp"

namespace asperity::fluid {

struct FluidMonitor {
  cfg::MonitorSpec spec;
  int body = -1;  // embedded body (force)
  Vec2 point = Vec2::Zero(), to = Vec2::Zero();
};

// The case's monitors on this fluid body; wrong ones fail with the case line.
std::vector<FluidMonitor> read_monitors(const cfg::CaseFile& c, const FluidField& f);
double monitor_value(const FluidMonitor& m, const FluidField& f);
std::vector<std::string> monitor_names(const std::vector<FluidMonitor>& monitors);

}  // namespace asperity::fluid
