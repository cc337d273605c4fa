#pragma once
// Acceleration of the coupled fixed point x = H(x): given the input x_k of an iteration and the
// output h_k = H(x_k), propose x_{k+1}. Vectors are the concatenated accelerated data sets,
// already scaled by the caller's per-data-set weights.
#include <Eigen/Dense>

#include <cmath>
#include <deque>
#include <memory>

#include "coupling_lib/core/config.hpp"
#include "coupling_lib/core/qr.hpp"

namespace asperity::coupling {

class Accelerator {
 public:
  virtual ~Accelerator() = default;
  // Called before the first iteration of each window (after a converged window or a cut-back).
  virtual void start_window(int window) = 0;
  virtual Eigen::VectorXd next(const Eigen::VectorXd& x, const Eigen::VectorXd& h) = 0;
  virtual void end_window() {}
  // The operator changed under us (active set, topology): forget every secant it built.
  virtual void forget_history() {}
  // The window failed and is redone smaller: what steered it there is not to be trusted.
  virtual void window_failed() { forget_history(); }
  // The operator changed between the previous iterate and this one: form no secant across the
  // change, keep the older ones.
  virtual void break_secant() { forget_history(); }
  // The caller's scaling changed by these per-entry factors: rescale what is stored.
  virtual void rescale(const Eigen::VectorXd& factor) {}
  // The last step was shortened by this factor (the iterate moved back towards the last solved
  // one): an accelerator that assumes its own step length must use the shorter one.
  virtual void step_shortened(double factor) {}
  // Columns currently used (IQN-ILS), for reports.
  virtual int columns() const { return 0; }
};

// The QR2 filter of the quasi-Newton methods: a column (newest first, matching the QR's order)
// nearly in the span of the newer ones carries no new information and goes; then the oldest
// beyond `max_columns`.
template <class Columns>
void filter_columns(QrFactorization& qr, Columns& cols, double filter, int max_columns) {
  for (int j = 1; j < qr.cols();) {
    if (std::abs(qr.R()(j, j)) < filter * cols[size_t(j)].v.norm()) {
      qr.remove(j);
      cols.erase(cols.begin() + j);
    } else {
      ++j;
    }
  }
  while (int(cols.size()) > max_columns) {
    qr.remove(qr.cols() - 1);
    cols.pop_back();
  }
}

class ConstantRelaxation final : public Accelerator {
 public:
  explicit ConstantRelaxation(double omega) : omega_(omega) {}
  void start_window(int) override {}
  Eigen::VectorXd next(const Eigen::VectorXd& x, const Eigen::VectorXd& h) override { return x + omega_ * (h - x); }

 private:
  double omega_;
};

// Aitken's dynamic relaxation: omega_k = -omega_{k-1} r_{k-1}.(r_k - r_{k-1}) / |r_k - r_{k-1}|^2,
// restarting from the initial relaxation in every window.
class Aitken final : public Accelerator {
 public:
  explicit Aitken(double omega0) : omega0_(omega0) {}
  void start_window(int) override { have_prev_ = false; }
  Eigen::VectorXd next(const Eigen::VectorXd& x, const Eigen::VectorXd& h) override;
  void forget_history() override { have_prev_ = false; }
  void rescale(const Eigen::VectorXd& f) override {
    if (have_prev_) prev_r_ = prev_r_.cwiseProduct(f);
  }
  // Aitken's update takes the last step to be omega r.
  void step_shortened(double factor) override { omega_ *= factor; }

 private:
  double omega0_, omega_ = 0;
  bool have_prev_ = false;
  Eigen::VectorXd prev_r_;
};

// Interface quasi-Newton with an inverse Jacobian from a least-squares model (IQN-ILS, Degroote
// et al. 2009): x_{k+1} = h_k + W a, a = argmin |V a + r_k|, with V the residual differences and
// W the output differences, newest first, kept from the last `reuse` windows. Nearly dependent
// columns are dropped by the QR2 filter (|R_jj| < filter |v_j|, oldest first).
class IqnIls final : public Accelerator {
 public:
  IqnIls(double omega0, int reuse, double filter, int max_columns, double drop_reused_above = 0)
      : omega0_(omega0),
        reuse_(reuse),
        filter_(filter),
        max_columns_(max_columns),
        drop_reused_above_(drop_reused_above) {}
  void start_window(int window) override;
  Eigen::VectorXd next(const Eigen::VectorXd& x, const Eigen::VectorXd& h) override;
  void forget_history() override;
  void break_secant() override { have_prev_ = false; }
  void rescale(const Eigen::VectorXd& factor) override;
  int columns() const override { return int(cols_.size()); }

 private:
  struct Column {
    Eigen::VectorXd v, w;
    int window;
  };
  void apply_filter();
  void drop_reused();  // the columns of earlier windows
  double omega0_;
  int reuse_;
  double filter_;
  int max_columns_;
  double drop_reused_above_;
  int window_ = 0;
  std::deque<Column> cols_;  // newest first, matching the QR's column order
  QrFactorization qr_;
  bool have_prev_ = false;
  Eigen::VectorXd prev_r_, prev_h_;
};

// Interface quasi-Newton with a multi-vector inverse Jacobian (IQN-IMVJ; Lindner, Mehl, Scheufele
// & Uekermann 2015): the inverse Jacobian J built in earlier windows is kept as a matrix and
// corrected by this window's secants, J_k = J + (W - J V) V^+, and x_{k+1} = h_k - J_k r_k. So
// the first iteration of a window takes a quasi-Newton step with J instead of a relaxation
// step, and old windows inform new ones without their secants competing in one least-squares
// problem. At the end of a window J becomes J_k. In the first window (no J) it is IQN-ILS
// without reuse. Dense: n^2 doubles for n accelerated values (at most `max_size`).
class IqnImvj final : public Accelerator {
 public:
  IqnImvj(double omega0, double filter, int max_columns, int max_size)
      : omega0_(omega0), filter_(filter), max_columns_(max_columns), max_size_(max_size) {}
  void start_window(int) override;
  Eigen::VectorXd next(const Eigen::VectorXd& x, const Eigen::VectorXd& h) override;
  void end_window() override;
  // This window's secants only: J stays, as the best guess of the changed operator.
  void forget_history() override;
  // J too: a Jacobian of earlier windows that led into a failed solve (a lift-off after the
  // loading, elements inverted by its steps) would lead every smaller retry there again.
  void window_failed() override {
    forget_history();
    J_.resize(0, 0);
  }
  void break_secant() override { have_prev_ = false; }
  void rescale(const Eigen::VectorXd& factor) override;
  int columns() const override { return int(cols_.size()); }
  bool has_jacobian() const { return J_.size() > 0; }

 private:
  struct Column {
    Eigen::VectorXd v, w, jv;  // residual and output differences, J v
  };
  void apply_filter();
  double omega0_, filter_;
  int max_columns_, max_size_;
  Eigen::MatrixXd J_;        // empty until a window ends with secants
  std::deque<Column> cols_;  // newest first
  QrFactorization qr_;
  bool have_prev_ = false;
  Eigen::VectorXd prev_r_, prev_h_;
};

std::unique_ptr<Accelerator> make_accelerator(const AccelerationConfig& c);

}  // namespace asperity::coupling
