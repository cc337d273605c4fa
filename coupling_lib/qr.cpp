#include "coupling_lib/qr.hpp"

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
  for (int k = 0; k < n_; ++k) {
    double x = Q_(k, i), y = Q_(k, i + 1);
    Q_(k, i) = c * x + s * y;
    Q_(k, i + 1) = -s * x + c * y;
  }
}

bool QrFactorization::insert_front(const Eigen::VectorXd& v) {
  const int m = cols();
  // Orthogonalise against Q twice (classical Gram-Schmidt with one re-orthogonalisation).
  Eigen::VectorXd s = Eigen::VectorXd::Zero(m), w = v;
  for (int pass = 0; pass < 2 && m > 0; ++pass) {
    Eigen::VectorXd ds = Q_.transpose() * w;
    w -= Q_ * ds;
    s += ds;
  }
  const double rho = w.norm(), vn = v.norm();
  if (!(vn > 0) || rho <= 1e-14 * vn) return false;
  // [v V] = [q Q] [[rho, 0], [s, R]]; then Givens from the bottom clear column 0 below the
  // diagonal, which leaves R upper Hessenberg; a second sweep makes it triangular again.
  Eigen::MatrixXd Q(n_, m + 1), R = Eigen::MatrixXd::Zero(m + 1, m + 1);
  Q.col(0) = w / rho;
  Q.rightCols(m) = Q_;
  R(0, 0) = rho;
  R.block(1, 0, m, 1) = s;
  R.bottomRightCorner(m, m) = R_;
  Q_ = std::move(Q);
  R_ = std::move(R);
  for (int i = m - 1; i >= 0; --i) rotate(i, 0);
  for (int i = 1; i < m; ++i) rotate(i, i);
  return true;
}

void QrFactorization::remove(int j) {
  const int m = cols();
  // Drop column j of R: columns j.. become upper Hessenberg; restore, then drop the last row.
  Eigen::MatrixXd R(m, m - 1);
  R.leftCols(j) = R_.leftCols(j);
  R.rightCols(m - 1 - j) = R_.rightCols(m - 1 - j);
  R_ = std::move(R);
  for (int k = j; k < m - 1; ++k) rotate(k, k);
  R_.conservativeResize(m - 1, m - 1);
  Q_.conservativeResize(n_, m - 1);
}

Eigen::VectorXd QrFactorization::solve(const Eigen::VectorXd& b) const {
  Eigen::VectorXd y = Q_.transpose() * b;
  return R_.triangularView<Eigen::Upper>().solve(y);
}

}  // namespace asperity::coupling
