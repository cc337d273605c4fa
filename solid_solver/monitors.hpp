#pragma once
// Monitored quantities of solid bodies: nodal displacement, velocity or position, reactions and
// energy; shared by the standalone run and the coupled participant.
#include <string>
#include <vector>

#include "config/case_file.hpp"
#include "config/monitor_spec.hpp"
#include "solid_solver/solid_field.hpp"

namespace asperity::solid {

struct Monitor {
  cfg::MonitorSpec spec;
  int node = -1;
  std::string boundary;
};

// Monitors of the case whose body is one of `fields` (others are skipped when `skip_others`,
// else they are an error).
std::vector<Monitor> read_monitors(const cfg::CaseFile& c, const std::vector<const SolidField*>& fields,
                                   bool skip_others = false);
double monitor_value(const Monitor& m, const SolidField& f);
std::vector<std::string> monitor_names(const std::vector<Monitor>& monitors);

}  // namespace asperity::solid
