#pragma once
// Compares a run of a poro layer with the reference solution its case names (`reference:`):
// Terzaghi (pressure along the column, settlement, first-step overshoot), Mandel (centre pressure)
// or the 1D reduction of the squeezed leakage layer (stationary leak rates). Writes the
// comparison as CSV into the run directory and the errors into the metrics.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "config/case_file.hpp"
#include "config/run_dir.hpp"
#include "poro_solver/poro_field.hpp"

namespace asperity::poro {

class ReferenceCheck {
 public:
  virtual ~ReferenceCheck() = default;
  // After every accepted step (step 1 is the first).
  virtual void record(const PoroField& f, double t, int step) = 0;
  virtual void finish(std::map<std::string, double>& metrics) = 0;
};

// Null if the layer names no reference. `step_times` are the run's step times: every comparison
// time must be one of them.
std::unique_ptr<ReferenceCheck> make_reference_check(const cfg::CaseFile& c, const YAML::Node& body, const PoroField& f,
                                                     const std::vector<double>& step_times, const RunDirectory& dir,
                                                     const std::string& prefix);

}  // namespace asperity::poro
