#include "coupling_lib/binding/restart_files.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "base/errors.hpp"
#include "base/run_context.hpp"

namespace asperity::coupling {

bool same_time(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(a)); }

std::string state_path(const std::string& checkpoint_dir, const std::string& name, bool previous) {
  return checkpoint_dir + "/" + name + (previous ? ".previous.state" : ".state");
}

RestartFiles::RestartFiles(const cfg::CaseFile& c, std::string name) : name_(std::move(name)) {
  const RunContext& run = RunContext::get();
  dir_ = run.path("checkpoint");
  every_ = c.root()["output"]["checkpoint_every"].as<int>();
  if (!run.restart_dir.empty()) {
    restart_dir_ = run.restart_dir;
    const YAML::Node start = c.root()["coupling"]["start"];
    if (!start) throw UserError("ASPERITY_RESTART_DIR is set but the case has no coupling.start");
    restart_t_ = start.as<double>();
  }
}

std::optional<StateFile> RestartFiles::restart_state() const {
  if (restart_dir_.empty()) return std::nullopt;
  for (bool previous : {false, true}) {
    const std::string path = state_path(restart_dir_, name_, previous);
    if (!std::filesystem::exists(path)) continue;
    StateFile s = StateFile::read(path);
    if (same_time(s.scalar("t"), restart_t_)) return s;
  }
  throw UserError("no state of '" + name_ + "' at t = " + std::to_string(restart_t_) + " in " + restart_dir_ +
                  " (looked for " + name_ + ".state and " + name_ + ".previous.state)");
}

int RestartFiles::windows_before(const std::optional<StateFile>& state) {
  return state && state->has(kWindowsDone) ? int(std::lround(state->scalar(kWindowsDone))) : 0;
}

std::map<std::string, std::vector<double>> coupling_values(const StateFile& s) {
  std::map<std::string, std::vector<double>> out;
  for (const std::string& n : s.names())
    if (n.rfind(kCouplingPrefix, 0) == 0) out[n.substr(kCouplingPrefix.size())] = s.get(n);
  return out;
}

void RestartFiles::write(const StateFile& s) const {
  std::filesystem::create_directories(dir_);
  const std::string latest = state_path(dir_, name_, false);
  if (std::filesystem::exists(latest)) std::filesystem::rename(latest, state_path(dir_, name_, true));
  s.write(latest);
}

}  // namespace asperity::coupling
