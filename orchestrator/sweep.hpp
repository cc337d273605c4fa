#pragma once
// `orchestrator sweep CASE --set key=v1,v2,... [--set other=a,b] [--metric NAME]`: runs every
// combination one after another, collects the metrics into sweep.csv and plots the chosen metric
// against wall time (a work-precision diagram) and against the swept parameter.
#include <string>
#include <vector>

namespace asperity::orchestrator {

int sweep(const std::string& case_path, const std::vector<std::string>& sets,
          const std::vector<std::string>& fixed_overrides, const std::string& metric, const std::string& out,
          bool force = false);

}  // namespace asperity::orchestrator
