#pragma once
// Follows the progress file the controller (or a standalone solver) appends to and shows it: on
// a terminal one live line (simulated time, bar, window, coupling iterations, residual, ETA),
// otherwise one plain line per window or step.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <string>
#include <vector>

namespace asperity::orchestrator {

class ProgressView {
 public:
  ProgressView(std::string path, bool terminal);
  void update();  // reads new lines and redraws
  void finish();  // ends the live line
  const std::vector<nlohmann::json>& windows() const { return windows_; }
  int steps() const { return int(windows_.size()); }

 private:
  void show(const nlohmann::json& j);
  std::string path_;
  bool terminal_;
  long offset_ = 0;
  std::string partial_;
  std::vector<nlohmann::json> windows_;  // completed windows or steps
  double start_;
  bool drawn_ = false;
};

}  // namespace asperity::orchestrator
