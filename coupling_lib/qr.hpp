#pragma once
// Thin QR factorisation V = Q R of a tall matrix whose columns are added at the front (newest
// first) and removed anywhere, each in O(n m) with Givens rotations: what IQN-ILS needs every
// coupling iteration, without refactorising from scratch.
#include <Eigen/Dense>

namespace asperity::coupling {

class QrFactorization {
 public:
  explicit QrFactorization(int rows = 0) : n_(rows), Q_(rows, 0), R_(0, 0) {}
  int rows() const { return n_; }
  int cols() const { return int(R_.cols()); }
  // Adds v as column 0. Returns false, leaving the factorisation as it was, if v lies in the span
  // of the existing columns to working precision.
  bool insert_front(const Eigen::VectorXd& v);
  void remove(int j);  // removes column j
  void clear() { Q_.resize(n_, 0); R_.resize(0, 0); }
  // argmin_a ||V a - b||
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
  const Eigen::MatrixXd& Q() const { return Q_; }
  const Eigen::MatrixXd& R() const { return R_; }

 private:
  // Rotates rows (i, i+1) of R and columns (i, i+1) of Q so that R(i+1, col) becomes zero.
  void rotate(int i, int col);
  int n_;
  Eigen::MatrixXd Q_, R_;
};

}  // namespace asperity::coupling
