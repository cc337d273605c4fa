#pragma once
// Follows the progress file the controller (or a standalone solver) appends to and shows it: on
// a terminal one live line (simulated time, bar, window, coupling iterations, residual, ETA),
// otherwise one plain line per window or step. A Newton solve that runs for more than a second
// adds its iteration and residual to the line (a plain line every few seconds off a terminal);
// the steps of refinement levels and study variants are shown under their run's name.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <string>
#include <vector>

namespace asperity::orchestrator {

// The wall time a run still needs after `elapsed` seconds, from a progress line: by the step
// count where the solver knows it (steps that grow make the time fraction a poor measure: a
// Terzaghi run showed "ETA 3 h 59 min" for 1.7 s), else by the simulated time.
double remaining_seconds(const nlohmann::json& line, double elapsed);

class ProgressView {
 public:
  ProgressView(std::string path, bool terminal);
  void update();  // reads new lines and redraws
  void finish();  // ends the live line
  const std::vector<nlohmann::json>& windows() const { return windows_; }
  int steps() const { return int(windows_.size()); }

 private:
  void show(const nlohmann::json& j);
  void show_newton(const nlohmann::json& j);
  std::string newton_;           // the live Newton text appended to the line, until the next line
  nlohmann::json last_;          // the last window, iteration or step line
  double last_newton_plain_ = -1e300;
  std::string path_;
  bool terminal_;
  long offset_ = 0;
  std::string partial_;
  std::vector<nlohmann::json> windows_;  // completed windows or steps
  double start_;
  bool drawn_ = false;
};

}  // namespace asperity::orchestrator
