#pragma once
// Monitored quantities of poro layers: nodal values (skeleton displacement, velocity, position,
// pore pressure, fluid velocity, porosity, seepage), reactions and leak rates through sections.
#include <map>
#include <string>
#include <vector>

#include "config/case_file.hpp"
#include "config/metrics.hpp"
#include "poro_solver/poro_field.hpp"

namespace asperity::poro {

struct Monitor {
  std::string name, type, quantity, component, boundary, section;
  int body = 0, node = -1;
  double scale = 1;
  TimeSeries series;
};

// Monitors of the case whose body is one of `fields`; others are skipped (they belong to other
// solvers of the scene).
std::vector<Monitor> read_monitors(const cfg::CaseFile& c, const std::vector<const PoroField*>& fields);
double monitor_value(const Monitor& m, const PoroField& f);

}  // namespace asperity::poro
