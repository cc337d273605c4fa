#include "coupling_lib/core/acceleration.hpp"

namespace asperity::coupling {

Eigen::VectorXd Aitken::next(const Eigen::VectorXd& x, const Eigen::VectorXd& h) {
  Eigen::VectorXd r = h - x;
  if (!have_prev_) {
    omega_ = omega0_;
  } else {
    Eigen::VectorXd dr = r - prev_r_;
    double d = dr.squaredNorm();
    if (d > 0) omega_ = -omega_ * prev_r_.dot(dr) / d;
  }
  prev_r_ = r;
  have_prev_ = true;
  return x + omega_ * r;
}

void IqnIls::start_window(int window) {
  window_ = window;
  have_prev_ = false;
  // Keep columns of the last `reuse` windows only (0 = this window only).
  while (!cols_.empty() && cols_.back().window < window - reuse_) {
    cols_.pop_back();
    qr_.remove(qr_.cols() - 1);
  }
}

void IqnIls::rescale(const Eigen::VectorXd& factor) {
  // Rebuild the factorisation from the oldest column to the newest with the new scaling.
  std::deque<Column> old;
  old.swap(cols_);
  qr_ = QrFactorization(int(factor.size()));
  for (auto it = old.rbegin(); it != old.rend(); ++it) {
    Column c{it->v.cwiseProduct(factor), it->w.cwiseProduct(factor), it->window};
    if (qr_.insert_front(c.v)) cols_.push_front(std::move(c));
  }
  apply_filter();
  if (have_prev_) {
    prev_r_ = prev_r_.cwiseProduct(factor);
    prev_h_ = prev_h_.cwiseProduct(factor);
  }
}

void IqnIls::forget_history() {
  cols_.clear();
  qr_.clear();
  have_prev_ = false;
}

void IqnIls::drop_reused() {
  while (!cols_.empty() && cols_.back().window < window_) {
    cols_.pop_back();
    qr_.remove(qr_.cols() - 1);
  }
}

void IqnIls::apply_filter() { filter_columns(qr_, cols_, filter_, max_columns_); }

Eigen::VectorXd IqnIls::next(const Eigen::VectorXd& x, const Eigen::VectorXd& h) {
  if (qr_.rows() != x.size()) {
    qr_ = QrFactorization(int(x.size()));
    cols_.clear();
  }
  Eigen::VectorXd r = h - x;
  if (have_prev_) {
    // Secants of earlier windows describe another flow; when the step they shaped raised the
    // residual many times over, the window goes on with its own.
    if (drop_reused_above_ > 0 && r.norm() > drop_reused_above_ * prev_r_.norm()) drop_reused();
    Column c{r - prev_r_, h - prev_h_, window_};
    // A step that left the residual as it was (by less than 0.1 %) adds no secant, so the least
    // squares over the same columns would propose the same step again: a false fixed point. The
    // columns are dropped and the iteration goes on by relaxation.
    if (!cols_.empty() && c.v.norm() < 1e-3 * r.norm()) {
      forget_history();
      prev_r_ = r;
      prev_h_ = h;
      have_prev_ = true;
      return x + omega0_ * r;
    }
    if (qr_.insert_front(c.v)) {
      cols_.push_front(std::move(c));
      apply_filter();
    }
  }
  prev_r_ = r;
  prev_h_ = h;
  have_prev_ = true;
  if (cols_.empty()) return x + omega0_ * r;
  Eigen::VectorXd a = qr_.solve(-r);
  Eigen::VectorXd out = h;
  for (size_t j = 0; j < cols_.size(); ++j) out += a[Eigen::Index(j)] * cols_[j].w;
  return out;
}

std::unique_ptr<Accelerator> make_accelerator(const AccelerationConfig& c) {
  using K = AccelerationConfig::Kind;
  switch (c.kind) {
    case K::none:
      return std::make_unique<ConstantRelaxation>(1.0);
    case K::constant:
      return std::make_unique<ConstantRelaxation>(c.initial_relaxation);
    case K::aitken:
      return std::make_unique<Aitken>(c.initial_relaxation);
    case K::iqn_ils:
      return std::make_unique<IqnIls>(c.initial_relaxation, c.reuse, c.filter, c.max_columns, c.drop_reused_above);
    case K::iqn_imvj:
      return std::make_unique<IqnImvj>(c.initial_relaxation, c.filter, c.max_columns, c.imvj_max_size);
  }
  return nullptr;
}

}  // namespace asperity::coupling
