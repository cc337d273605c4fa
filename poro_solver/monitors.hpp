#pragma once
// Monitored quantities of poro layers: nodal values (skeleton displacement, velocity, position,
// pore pressure, fluid velocity, porosity, seepage), reactions and leak rates through sections.
#include <string>
#include <vector>

#include "config/case_file.hpp"
#include "config/monitor_spec.hpp"
#include "poro_solver/poro_field.hpp"

namespace asperity::poro {

struct Monitor {
  cfg::MonitorSpec spec;
  int node = -1;
  std::string boundary, section;
};

// Monitors of the case whose body is one of `fields`; others are skipped (they belong to other
// solvers of the scene).
std::vector<Monitor> read_monitors(const cfg::CaseFile& c, const std::vector<const PoroField*>& fields);
double monitor_value(const Monitor& m, const PoroField& f);
std::vector<std::string> monitor_names(const std::vector<Monitor>& monitors);

}  // namespace asperity::poro
