#include <gtest/gtest.h>

#include <cmath>

#include "fem/newton.hpp"
#include "fem/petsc.hpp"

using namespace asperity;

namespace {
// R(x) = (x0^3 + x1 - c, x1^3 - x0 + 1): a small nonlinear system with a PETSc Jacobian.
class Cubic : public NonlinearProblem {
 public:
  explicit Cubic(double c) : c_(c) {
    ensure_petsc();
    MatCreateSeqAIJ(PETSC_COMM_SELF, 2, 2, 2, nullptr, &J_);
    x_ = {0.5, 0.5};
  }
  ~Cubic() override { MatDestroy(&J_); }
  void assemble(bool with_jacobian) override {
    r_ = {x_[0] * x_[0] * x_[0] + x_[1] - c_, x_[1] * x_[1] * x_[1] - x_[0] + 1};
    if (!with_jacobian) return;
    PetscInt idx[2] = {0, 1};
    double v[4] = {3 * x_[0] * x_[0], 1, -1, 3 * x_[1] * x_[1]};
    MatSetValues(J_, 2, idx, 2, idx, v, INSERT_VALUES);
    MatAssemblyBegin(J_, MAT_FINAL_ASSEMBLY);
    MatAssemblyEnd(J_, MAT_FINAL_ASSEMBLY);
  }
  std::span<const double> residual() const override { return r_; }
  Mat jacobian() const override { return J_; }
  void update(std::span<const double> d, double a) override { x_[0] += a * d[0], x_[1] += a * d[1]; }
  double state_norm() const override { return std::hypot(x_[0], x_[1]); }
  std::vector<double> x_, r_;

 private:
  double c_;
  Mat J_;
};
}  // namespace

TEST(Newton, ConvergesQuadratically) {
  Cubic p(9.0);
  LinearSolver ls;
  NewtonOptions o;
  o.rtol = 1e-14;
  o.atol = 1e-13;
  auto rep = solve_newton(p, ls, o, Logger("test"));
  ASSERT_TRUE(rep.converged) << rep.failure;
  EXPECT_LE(rep.iterations, 10);
  EXPECT_NEAR(p.r_[0], 0, 1e-12);
  EXPECT_NEAR(p.r_[1], 0, 1e-12);
  // Quadratic convergence: near the root each residual is at most ~ C r^2 of the previous.
  auto& r = rep.residuals;
  ASSERT_GE(r.size(), 3u);
  size_t k = r.size() - 2;
  EXPECT_LT(r[k + 1], 10 * r[k] * r[k] + 1e-14);
}

TEST(Newton, ReportsFailureWithHistory) {
  Cubic p(9.0);
  LinearSolver ls;
  NewtonOptions o;
  o.max_iterations = 1;
  auto rep = solve_newton(p, ls, o, Logger("test"));
  EXPECT_FALSE(rep.converged);
  EXPECT_NE(rep.failure.find("no convergence in 1 iterations"), std::string::npos);
  EXPECT_NE(rep.history().find("residual"), std::string::npos);
}
