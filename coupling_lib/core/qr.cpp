#include "coupling_lib/core/qr.hpp"

#include <cmath>

namespace asperity::coupling {

void QrFactorization::rotate(int i, int col) {
  double a = R_(i, col), b = R_(i + 1, col);
  double r = std::hypot(a, b);
  if (r == 0) return;
  double c = a / r, s = b / r;
  for (int k = 0; k < R_.cols(); ++k) {
    double x = R_(i, k), y = R_(i + 1, k);
    R_(i, k) = c * x + s * y;
    R_(i + 1, k) = -s * x + c * y;
  }
  R_(i + 1, col) = 0;
  double* qi = store_.col(start_ + i).data();
  double* qj = store_.col(start_ + i + 1).data();
  for (int k = 0; k < n_; ++k) {
    double x = qi[k], y = qj[k];
    qi[k] = c * x + s * y;
    qj[k] = -s * x + c * y;
  }
}

void QrFactorization::make_room() {
  // Move the columns to the back of a block with room for as many again in front.
  const int cap = std::max(8, 2 * (m_ + 1));
  Eigen::MatrixXd bigger(n_, cap);
  bigger.rightCols(m_) = store_.middleCols(start_, m_);
  store_ = std::move(bigger);
  start_ = cap - m_;
}

bool QrFactorization::insert_front(const Eigen::VectorXd& v) {
  const int m = m_;
  Eigen::VectorXd s = Eigen::VectorXd::Zero(m), w = v;
  for (int pass = 0; pass < 2 && m > 0; ++pass) {  // Gram-Schmidt with re-orthogonalisation
    Eigen::VectorXd ds = Q().transpose() * w;
    w.noalias() -= Q() * ds;
    s += ds;
  }
  const double rho = w.norm(), vn = v.norm();
  if (!(vn > 0) || rho <= 1e-14 * vn) return false;
  if (start_ == 0) make_room();
  --start_;
  ++m_;
  store_.col(start_) = w / rho;
  // [v V] = [q Q] [[rho, 0], [s, R]]; Givens from the bottom clear column 0 below the diagonal,
  // which leaves R upper Hessenberg; a second sweep makes it triangular again.
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(m + 1, m + 1);
  R(0, 0) = rho;
  R.block(1, 0, m, 1) = s;
  R.bottomRightCorner(m, m) = R_;
  R_ = std::move(R);
  for (int i = m - 1; i >= 0; --i) rotate(i, 0);
  for (int i = 1; i < m; ++i) rotate(i, i);
  return true;
}

void QrFactorization::remove(int j) {
  const int m = m_;
  // Drop column j of R: columns j.. become upper Hessenberg; restore, then drop the last row and
  // the last column of Q.
  Eigen::MatrixXd R(m, m - 1);
  R.leftCols(j) = R_.leftCols(j);
  R.rightCols(m - 1 - j) = R_.rightCols(m - 1 - j);
  R_ = std::move(R);
  for (int k = j; k < m - 1; ++k) rotate(k, k);
  R_.conservativeResize(m - 1, m - 1);
  --m_;
}

Eigen::VectorXd QrFactorization::solve(const Eigen::VectorXd& b) const {
  Eigen::VectorXd y = Q().transpose() * b;
  return R_.triangularView<Eigen::Upper>().solve(y);
}

}  // namespace asperity::coupling
