#pragma once
// `orchestrator run CASE --restart-from RUN_DIR`: the latest time at which every participant of
// the case left a restart state in RUN_DIR/checkpoint (coupling_lib/restart_files.hpp).
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "config/case_file.hpp"

namespace asperity::orchestrator {

struct RestartPoint {
  std::string checkpoint_dir;
  double t = 0;
};

// Throws UserError when the directory has no checkpoint, a participant has no state, or the
// participants' states have no time in common.
RestartPoint find_restart(const std::string& run_dir, const std::vector<std::string>& participants);

// What a restart state belongs to (checkpoint/scene.json, written when a coupled run starts):
// the case's name, time mode, bodies with their types and materials, interfaces and coupling
// data. Grids, meshes, tolerances, loads and the time step may change across a restart; these
// may not.
nlohmann::json scene_fingerprint(const cfg::CaseFile& c);
// Where two fingerprints differ, as "path: before -> now" lines (empty: compatible).
std::vector<std::string> fingerprint_differences(const nlohmann::json& before, const nlohmann::json& now);
// Throws UserError naming the differences if RUN_DIR/checkpoint/scene.json exists and differs.
void check_restart_scene(const std::string& run_dir, const cfg::CaseFile& c);

}  // namespace asperity::orchestrator
