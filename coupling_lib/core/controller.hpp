#pragma once
// The coupling decisions, free of any transport: given every data set's output of an iteration,
// measure convergence, detect divergence, accelerate, and say what happens next. The controller
// participant owns one; unit tests drive it directly.
#include <Eigen/Dense>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coupling_lib/core/acceleration.hpp"
#include "coupling_lib/core/config.hpp"
#include "coupling_lib/core/records.hpp"

namespace asperity::coupling {

class Controller {
 public:
  // What every participant does next (the wire's Status.Action carries it).
  enum class Action { iterate, window_done, cutback, abort };
  struct Decision {
    Action action;
    std::string reason;
  };

  // `sizes`: number of values of every data set; `initial`: their values before the first
  // window (missing = zero).
  Controller(const CouplingConfig& c, const std::map<std::string, int>& sizes,
             const std::map<std::string, Eigen::VectorXd>& initial);

  // One iteration: `outputs` holds every data set as written in this iteration.
  Decision iterate(const std::map<std::string, Eigen::VectorXd>& outputs, bool topology_changed, double cutback_factor,
                   const std::string& cutback_reason, const std::string& unacceptable_reason = "");

  // The value readers use next (after iterate: for the next iteration or window).
  const Eigen::VectorXd& input(const std::string& data) const { return inputs_.at(data); }
  int window() const { return window_; }
  int iteration() const { return iteration_; }
  double window_start() const { return t_; }
  double window_size() const { return size_; }
  bool done() const { return done_; }
  const std::vector<WindowRecord>& records() const { return records_; }
  // Every data set's value at the end of the last completed window (empty before the first).
  const std::map<std::string, Eigen::VectorXd>& window_values() const { return previous_window_; }
  int acceleration_columns() const { return accel_ ? accel_->columns() : 0; }

 private:
  void begin_window();
  Eigen::VectorXd gather(const std::map<std::string, Eigen::VectorXd>& v) const;
  void scatter(const Eigen::VectorXd& x);
  void update_weights(const std::map<std::string, Eigen::VectorXd>& outputs);
  std::string residual_text(const std::vector<MeasureResult>& m) const;
  std::string where() const;  // "window 3 (t = 0.2), iteration 2", for messages
  // The named steps of iterate().
  Decision backtrack_or_cut_back(double factor, const std::string& reason);
  Decision cut_back(const std::string& why, double factor);
  std::optional<Decision> check_finite(const std::map<std::string, Eigen::VectorXd>& outputs);
  std::vector<MeasureResult> measure(const std::map<std::string, Eigen::VectorXd>& outputs) const;
  void finish_window(const std::map<std::string, Eigen::VectorXd>& outputs, bool converged);
  Decision out_of_iterations(const std::map<std::string, Eigen::VectorXd>& outputs,
                             const std::vector<MeasureResult>& measures);
  Decision accelerate(const std::map<std::string, Eigen::VectorXd>& outputs, bool topology_changed,
                      const std::vector<MeasureResult>& measures);

  CouplingConfig c_;
  std::map<std::string, int> sizes_;
  std::vector<std::string> accelerated_;
  std::map<std::string, Eigen::VectorXd> inputs_, window_start_inputs_;
  std::map<std::string, Eigen::VectorXd> previous_window_;  // converged values of the last window
  // extrapolation: change per unit time over the last window, so a window of any size (a cut-back
  // too) starts from previous_window_ + size * rate
  std::map<std::string, Eigen::VectorXd> rate_;
  std::unique_ptr<Accelerator> accel_;
  Eigen::VectorXd weights_;  // per entry of the accelerated vector
  bool weights_set_ = false;
  std::map<std::string, double> largest_rms_;  // per accelerated data set, over the run so far
  int window_ = 0, iteration_ = 0, cutbacks_in_window_ = 0;
  // Backtracks of the window over its cut-backs (reported), and of its current size (the budget).
  int backtracks_in_window_ = 0, backtracks_in_attempt_ = 0;
  // The inputs of the window's last iteration that every participant solved (backtracking).
  std::map<std::string, Eigen::VectorXd> last_solved_inputs_;
  double t_ = 0, size_ = 0, first_residual_ = 0;
  bool done_ = false;
  std::vector<WindowRecord> records_;
};

}  // namespace asperity::coupling
