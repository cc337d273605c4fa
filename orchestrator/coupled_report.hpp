#pragma once
// What a coupled run reports beyond the participants' own numbers: the per-iteration and
// per-window coupling tables (from the controller's progress lines) and the case's metrics
// derived from the monitor series every participant wrote.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "config/case_file.hpp"

namespace asperity::orchestrator {

// Writes DIR/coupling_iterations.csv and DIR/coupling_windows.csv: residual per data set, every
// participant's solve time, acceleration, wall time and coupling overhead (wall minus the solves:
// their sum for serial schemes, the longest for parallel ones). Returns the summary's timing
// part: solve_s per participant, acceleration_s, overhead_s, overhead_share, wall_s.
nlohmann::json write_coupling_tables(const std::string& dir, bool serial);

// The monitors of DIR/<participant>_monitors.csv (final values) and the case's `metrics` derived
// from them. A metric that cannot be computed is reported in `error` and skipped.
nlohmann::json monitor_metrics(const cfg::CaseFile& c, const std::string& dir,
                               const std::vector<std::string>& participants, std::string& error,
                               std::vector<std::string>* skipped = nullptr);

}  // namespace asperity::orchestrator
