#pragma once
// Monitored quantities of solid bodies (time series and the metrics derived from them), shared by
// the standalone run and the coupled participant.
#include <memory>
#include <map>
#include <string>
#include <vector>

#include "config/case_file.hpp"
#include "config/metrics.hpp"
#include "solid_solver/solid_field.hpp"

namespace asperity::solid {

struct Monitor {
  std::string name;
  std::string type, quantity, component, boundary;
  int body = 0, node = -1;
  double scale = 1;
  TimeSeries series;
};

// Monitors of the case whose body is one of `fields` (others are skipped when `skip_others`,
// else they are an error).
std::vector<Monitor> read_monitors(const cfg::CaseFile& c, const std::vector<const SolidField*>& fields,
                                   bool skip_others = false);
double monitor_value(const Monitor& m, const SolidField& f);
// Final values of the monitors and the case's derived metrics of them.
void derive_metrics(const cfg::CaseFile& c, const std::vector<Monitor>& monitors,
                    std::map<std::string, double>& metrics);

}  // namespace asperity::solid
