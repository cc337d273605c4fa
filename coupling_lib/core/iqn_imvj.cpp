#include "coupling_lib/core/acceleration.hpp"
#include "coupling_lib/core/errors.hpp"

namespace asperity::coupling {

void IqnImvj::start_window(int) {
  cols_.clear();
  qr_.clear();
  have_prev_ = false;
}

void IqnImvj::forget_history() {
  cols_.clear();
  qr_.clear();
  have_prev_ = false;
}

void IqnImvj::rescale(const Eigen::VectorXd& f) {
  // In scaled coordinates J maps residuals to outputs: J' = D J D^-1.
  if (J_.size()) J_ = f.asDiagonal() * J_ * f.cwiseInverse().asDiagonal();
  std::deque<Column> old;
  old.swap(cols_);
  qr_ = QrFactorization(int(f.size()));
  for (auto it = old.rbegin(); it != old.rend(); ++it) {
    Column c{it->v.cwiseProduct(f), it->w.cwiseProduct(f), Eigen::VectorXd()};
    if (J_.size()) c.jv = J_ * c.v;
    if (qr_.insert_front(c.v)) cols_.push_front(std::move(c));
  }
  apply_filter();
  if (have_prev_) prev_r_ = prev_r_.cwiseProduct(f), prev_h_ = prev_h_.cwiseProduct(f);
}

void IqnImvj::apply_filter() { filter_columns(qr_, cols_, filter_, max_columns_); }

Eigen::VectorXd IqnImvj::next(const Eigen::VectorXd& x, const Eigen::VectorXd& h) {
  if (x.size() > max_size_)
    throw CouplingError("iqn-imvj keeps an n x n matrix; " + std::to_string(x.size()) +
                        " accelerated values exceed its limit of " + std::to_string(max_size_) + " (use iqn-ils)");
  if (qr_.rows() != x.size()) {  // another interface: nothing learnt applies
    qr_ = QrFactorization(int(x.size()));
    cols_.clear();
    J_.resize(0, 0);
  }
  const Eigen::VectorXd r = h - x;
  if (have_prev_) {
    Column c{r - prev_r_, h - prev_h_, Eigen::VectorXd()};
    // As in IQN-ILS: a step that left the residual as it was adds no secant (a false fixed point).
    if (!cols_.empty() && c.v.norm() < 1e-3 * r.norm()) {
      forget_history();
      prev_r_ = r, prev_h_ = h, have_prev_ = true;
      return J_.size() ? Eigen::VectorXd(h - J_ * r) : Eigen::VectorXd(x + omega0_ * r);
    }
    if (J_.size()) c.jv = J_ * c.v;
    if (qr_.insert_front(c.v)) {
      cols_.push_front(std::move(c));
      apply_filter();
    }
  }
  prev_r_ = r, prev_h_ = h, have_prev_ = true;
  if (cols_.empty()) return J_.size() ? Eigen::VectorXd(h - J_ * r) : Eigen::VectorXd(x + omega0_ * r);
  const Eigen::VectorXd a = qr_.solve(-r);
  Eigen::VectorXd out = h;
  if (J_.size()) out -= J_ * r;
  for (size_t j = 0; j < cols_.size(); ++j)
    out += a[Eigen::Index(j)] * (J_.size() ? Eigen::VectorXd(cols_[j].w - cols_[j].jv) : cols_[j].w);
  return out;
}

void IqnImvj::end_window() {
  if (cols_.empty()) return;
  const Eigen::Index n = qr_.rows(), m = qr_.cols();
  if (J_.size() == 0) J_ = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd D(n, m);  // W - J V
  for (Eigen::Index j = 0; j < m; ++j) D.col(j) = cols_[size_t(j)].w - (cols_[size_t(j)].jv.size() ? cols_[size_t(j)].jv : Eigen::VectorXd::Zero(n));
  // J += D V^+ with V^+ = R^-1 Q^T.
  const Eigen::MatrixXd DRinv = qr_.R().transpose().triangularView<Eigen::Lower>().solve(D.transpose()).transpose();
  J_.noalias() += DRinv * qr_.Q().transpose();
}

}  // namespace asperity::coupling
