#pragma once
// Restart files of a coupled participant under the orchestrator. Every `output.checkpoint_every`
// completed windows, after the last one and when the coupling stops on a failure, the
// participant's accepted state goes to
// $ASPERITY_RUN_DIR/checkpoint/<name>.state (the one before is kept as <name>.previous.state, so
// that a run stopped while its participants write still has a set of one time).
// `orchestrator run --restart-from DIR` sets ASPERITY_RESTART_DIR and coupling.start; the
// participant then starts from the state of that time.
#include <optional>
#include <string>

#include "config/case_file.hpp"
#include "fem/state_file.hpp"

namespace asperity::coupling {

class RestartFiles {
 public:
  RestartFiles(const cfg::CaseFile& c, std::string name);
  // The state this run starts from, or none (not a restart).
  std::optional<StateFile> restart_state() const;
  // After a completed window (count = windows completed so far, last = the run's final one):
  // calls save(state) and writes it when a checkpoint is due.
  template <class Save>
  void window_done(int count, bool last, Save save) const {
    if (dir_.empty() || !(last || (every_ > 0 && count % every_ == 0))) return;
    StateFile s;
    save(s);
    write(s);
  }
  // The run stops in a window that did not converge: the last accepted state, so that it can be
  // continued from there (with other settings) instead of from the last periodic checkpoint.
  template <class Save>
  void run_failed(Save save) const {
    if (dir_.empty()) return;
    StateFile s;
    save(s);
    write(s);
  }

 private:
  void write(const StateFile& s) const;
  std::string name_, dir_, restart_dir_;
  double restart_t_ = 0;
  int every_ = 0;
};

// The state files of participant `name` in a checkpoint directory, latest first.
std::string state_path(const std::string& checkpoint_dir, const std::string& name, bool previous);

}  // namespace asperity::coupling
