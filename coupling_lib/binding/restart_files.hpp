#pragma once
// Restart files of a coupled participant under the orchestrator. Every `output.checkpoint_every`
// completed windows, after the last one and when the coupling stops on a failure, the
// participant's accepted state goes to
// $ASPERITY_RUN_DIR/checkpoint/<name>.state (the one before is kept as <name>.previous.state, so
// that a run stopped while its participants write still has a set of one time).
// `orchestrator run --restart-from DIR` sets ASPERITY_RESTART_DIR and coupling.start; the
// participant then starts from the state of that time. Field: save_state(StateFile&) const.
#include <map>
#include <optional>
#include <string>

#include "config/case_file.hpp"
#include "coupling_lib/core/errors.hpp"
#include "coupling_lib/core/participant.hpp"
#include "fem/state_file.hpp"

namespace asperity::coupling {

inline const std::string kCouplingPrefix = "coupling.";
// The coupling data values a controller's state carries (empty for the other participants').
std::map<std::string, std::vector<double>> coupling_values(const StateFile& s);

class RestartFiles {
 public:
  RestartFiles(const cfg::CaseFile& c, std::string name);
  // The state this run starts from, or none (not a restart).
  std::optional<StateFile> restart_state() const;
  // Windows the runs before this one completed (0 unless a restart): window numbers go on from
  // there in the progress lines and coupling tables, so a restarted run continues the numbering.
  static int windows_before(const std::optional<StateFile>& state);
  void continue_count(int windows_before) { windows_before_ = windows_before; }
  // After every completed window (last: the run's final one): writes the state when it is due.
  // The controller's state carries every data set's value at the window's end as well
  // (Participant::window_values), from which a restart starts the first window.
  template <class Field>
  void window_done(const Field& field, const Participant& p, bool last) {
    ++windows_;
    if (last || (every_ > 0 && windows_ % every_ == 0)) save(field, p);
  }
  // Runs the coupling loop; should the coupling stop on a failure (a window not converged), the
  // last accepted state is written first, so that the run can be continued from there.
  template <class Field, class Loop>
  auto keep_state_on_failure(const Field& field, const Participant& p, Loop loop) const {
    try {
      return loop();
    } catch (const ConvergenceError&) {
      save(field, p);
      throw;
    }
  }

 private:
  template <class Field>
  void save(const Field& field, const Participant& p) const {
    if (dir_.empty()) return;
    StateFile s;
    field.save_state(s);
    for (auto& [name, v] : p.window_values()) s.put(kCouplingPrefix + name, std::move(v));
    s.put(kWindowsDone, double(windows_before_ + windows_));
    write(s);
  }
  void write(const StateFile& s) const;
  std::string name_, dir_, restart_dir_;
  double restart_t_ = 0;
  int every_ = 0, windows_ = 0, windows_before_ = 0;
  static inline const std::string kWindowsDone = "run.windows_done";
};

// The state files of participant `name` in a checkpoint directory, latest first.
std::string state_path(const std::string& checkpoint_dir, const std::string& name, bool previous);
// Two participants' state times of the same window (equal to round-off).
bool same_time(double a, double b);

}  // namespace asperity::coupling
