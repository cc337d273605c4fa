#pragma once
// Thin QR factorisation V = Q R of a tall matrix whose columns are added at the front (newest
// first) and removed anywhere, each in O(n m) with Givens rotations: what IQN-ILS needs every
// coupling iteration, without refactorising from scratch. Q lives in a preallocated block with
// free space in front, so adding a column copies nothing.
#include <Eigen/Dense>

namespace asperity::coupling {

class QrFactorization {
 public:
  explicit QrFactorization(int rows = 0) : n_(rows) {}
  int rows() const { return n_; }
  int cols() const { return m_; }
  // Adds v as column 0. Returns false, leaving the factorisation as it was, if v lies in the span
  // of the existing columns to working precision.
  bool insert_front(const Eigen::VectorXd& v);
  void remove(int j);  // removes column j
  void clear() {
    m_ = 0;
    start_ = int(store_.cols());
    R_.resize(0, 0);
  }
  // argmin_a ||V a - b||
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
  auto Q() const { return store_.middleCols(start_, m_); }
  const Eigen::MatrixXd& R() const { return R_; }

 private:
  // Rotates rows (i, i+1) of R and columns (i, i+1) of Q so that R(i+1, col) becomes zero.
  void rotate(int i, int col);
  void make_room();  // free space in front of the columns
  int n_, m_ = 0, start_ = 0;
  Eigen::MatrixXd store_;  // n x capacity; the columns are store_.middleCols(start_, m_)
  Eigen::MatrixXd R_;
};

}  // namespace asperity::coupling
