#pragma once
// Coupled runs: what the solves of one step (a coupling window) had active. Once the active
// cells or the ghost-penalty faces have changed twice between solves of the step, every cell
// active and every face penalised in some solve of it stays so (a covered cell as a ghost-only
// cell), and every aggregated cell stays aggregated, until the step is accepted: the sets then
// only grow, and the coupling iterations see no operator flipping back and forth (docs/fsi.md).
#include <vector>

namespace asperity::fluid {

class StepRetention {
 public:
  void enable(bool on) { enabled_ = on; }
  bool enabled() const { return enabled_; }
  // Before a solve of the step to t_new: another target (a coupling cut-back) starts afresh.
  void begin_solve(double t_new) {
    if (solved_ && t_new != target_) forget();
    target_ = t_new;
  }
  void solved() { solved_ = true; }
  // Whether retention holds for this solve (one change is the solid settling; a second is the
  // start of flipping back and forth), and the cells the cut must keep active then.
  std::vector<char> engage() {
    retaining_ = enabled_ && changes_ >= 2;
    return retaining_ ? cells_ : std::vector<char>{};
  }
  bool retaining() const { return retaining_; }
  // What a solve had: its active cells, its hosts (h != c: aggregated), whether its operator
  // differed from the solve before.
  void record_cells(const std::vector<char>& active) {
    if (!enabled_) return;
    cells_.resize(active.size(), 0);
    for (size_t c = 0; c < active.size(); ++c) cells_[c] = cells_[c] || active[c];
  }
  void record_hosts(const std::vector<int>& hosts) {
    if (!enabled_) return;
    hosts_.resize(hosts.size(), -1);
    for (size_t c = 0; c < hosts.size(); ++c)
      if (hosts[c] != int(c)) hosts_[c] = hosts[c];
  }
  void record_change(bool changed) {
    if (solved_ && changed) ++changes_;
  }
  // The host a cell had in a solve of this step while retaining, or -1.
  int frozen_host(int c) const { return retaining_ && !hosts_.empty() ? hosts_[size_t(c)] : -1; }
  // Every face keeps the largest ghost weight it had in a solve of this step while its two cells
  // are active (`both_active(f)`).
  template <class BothActive>
  void merge_ghost(std::vector<double>& weight, BothActive both_active) {
    if (!enabled_) return;
    ghost_.resize(weight.size(), 0.0);
    for (size_t f = 0; f < weight.size(); ++f) {
      if (retaining_ && both_active(f)) weight[f] = std::max(weight[f], ghost_[f]);
      ghost_[f] = std::max(ghost_[f], weight[f]);
    }
  }
  // The step was accepted, or redone with another size.
  void forget() {
    cells_.assign(cells_.size(), 0);
    ghost_.assign(ghost_.size(), 0.0);
    hosts_.assign(hosts_.size(), -1);
    changes_ = 0;
    solved_ = false;
  }

 private:
  bool enabled_ = false, retaining_ = false, solved_ = false;
  double target_ = 0;  // the end time the solves of the current step aimed at
  int changes_ = 0;    // active-set or ghost-face changes between solves
  std::vector<char> cells_;
  std::vector<double> ghost_;
  std::vector<int> hosts_;
};

}  // namespace asperity::fluid
