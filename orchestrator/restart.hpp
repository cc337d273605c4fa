#pragma once
// `orchestrator run CASE --restart-from RUN_DIR`: the latest time at which every participant of
// the case left a restart state in RUN_DIR/checkpoint (coupling_lib/restart_files.hpp).
#include <string>
#include <vector>

namespace asperity::orchestrator {

struct RestartPoint {
  std::string checkpoint_dir;
  double t = 0;
};

// Throws UserError when the directory has no checkpoint, a participant has no state, or the
// participants' states have no time in common.
RestartPoint find_restart(const std::string& run_dir, const std::vector<std::string>& participants);

}  // namespace asperity::orchestrator
