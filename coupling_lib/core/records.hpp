#pragma once
// What the coupling measured in each window: per data set the last iteration's change, and per
// window its iterations, cut-backs, backtracks and quasi-Newton columns (coupling reports).
#include <string>
#include <vector>

namespace asperity::coupling {

struct MeasureResult {
  std::string data;
  double change = 0, norm = 0;  // ||h - x|| and ||h||
  bool satisfied = false;
};

struct WindowRecord {
  int window = 0;
  double t_start = 0, size = 0;
  int iterations = 0;
  bool converged = false;
  int cutbacks = 0;
  int backtracks = 0;                   // iterates moved back after a participant could not solve them
  int columns = 0;                      // IQN-ILS columns at the end of the window
  std::vector<MeasureResult> measures;  // of the last iteration
  double acceleration_s = 0;
};

}  // namespace asperity::coupling
