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

namespace {
// Potential Pi = K/2 (u + v^2/2)^2 + v^2/2 - f v: a stiff "axial" unknown u stretched by the
// rotation of a soft "bending" unknown v, the way a slender beam's fibres are stretched by its
// deflection. From rest the Newton step is the linear one (u = 0, v = f): it stretches the stiff
// spring, the residual norm grows ~K f / 2 fold although the energy falls.
class StretchedBeam : public NonlinearProblem {
 public:
  StretchedBeam(double K, double f) : K_(K), f_(f) {
    ensure_petsc();
    MatCreateSeqAIJ(PETSC_COMM_SELF, 2, 2, 2, nullptr, &J_);
  }
  ~StretchedBeam() override { MatDestroy(&J_); }
  void assemble(bool with_jacobian) override {
    double u = x_[0], v = x_[1], e = u + 0.5 * v * v;
    r_ = {K_ * e, K_ * e * v + v - f_};
    if (!with_jacobian) return;
    PetscInt idx[2] = {0, 1};
    double a[4] = {K_, K_ * v, K_ * v, K_ * (v * v + e) + 1};
    MatSetValues(J_, 2, idx, 2, idx, a, INSERT_VALUES);
    MatAssemblyBegin(J_, MAT_FINAL_ASSEMBLY);
    MatAssemblyEnd(J_, MAT_FINAL_ASSEMBLY);
  }
  std::span<const double> residual() const override { return r_; }
  Mat jacobian() const override { return J_; }
  void update(std::span<const double> d, double a) override { x_[0] += a * d[0], x_[1] += a * d[1]; }
  double state_norm() const override { return std::hypot(x_[0], x_[1]); }
  std::vector<double> x_{0, 0}, r_;

 private:
  double K_, f_;
  Mat J_;
};

NewtonReport solve_stretched(LineSearch ls, StretchedBeam& p) {
  LinearSolver solver;
  NewtonOptions o;
  o.line_search = ls;
  o.rtol = 1e-10;
  o.atol = 1e-20;
  return solve_newton(p, solver, o, Logger("test"));
}
}  // namespace

TEST(Newton, WatchdogTakesTheFullStepsOfASlenderBody) {
  // large load: the full step raises the residual 5e4-fold, the next one lands on the root
  StretchedBeam by_watchdog(1e6, 0.1), by_residual(1e6, 0.1);
  auto w = solve_stretched(LineSearch::watchdog, by_watchdog);
  auto r = solve_stretched(LineSearch::residual, by_residual);
  ASSERT_TRUE(w.converged) << w.failure << w.history();
  EXPECT_LE(w.iterations, 4);
  EXPECT_EQ(w.step_lengths.front(), 1.0);
  EXPECT_GT(w.residuals[1], 1e3 * w.residuals[0]);
  // the plain residual test cuts the first step to ~1e-3 and does not get there in 25
  EXPECT_LT(r.step_lengths.front(), 0.01);
  EXPECT_FALSE(r.converged);
  // the root: e = 0, v = f
  EXPECT_NEAR(by_watchdog.x_[1], 0.1, 1e-10);
  EXPECT_NEAR(by_watchdog.x_[0], -0.005, 1e-10);
}

namespace {
// R(x) = atan(x): full Newton steps from |x| > 1.39 diverge (each overshoots further).
class Arctan : public NonlinearProblem {
 public:
  Arctan() {
    ensure_petsc();
    MatCreateSeqAIJ(PETSC_COMM_SELF, 1, 1, 1, nullptr, &J_);
  }
  ~Arctan() override { MatDestroy(&J_); }
  void assemble(bool with_jacobian) override {
    r_ = {std::atan(x_)};
    if (!with_jacobian) return;
    PetscInt i = 0;
    double d = 1 / (1 + x_ * x_);
    MatSetValues(J_, 1, &i, 1, &i, &d, INSERT_VALUES);
    MatAssemblyBegin(J_, MAT_FINAL_ASSEMBLY);
    MatAssemblyEnd(J_, MAT_FINAL_ASSEMBLY);
  }
  std::span<const double> residual() const override { return r_; }
  Mat jacobian() const override { return J_; }
  void update(std::span<const double> d, double a) override { x_ += a * d[0]; }
  double state_norm() const override { return std::abs(x_); }
  double x_ = 3;
  std::vector<double> r_;

 private:
  Mat J_;
};
}  // namespace

TEST(Newton, WatchdogReturnsAndBacktracksWhenFullStepsDiverge) {
  Arctan none, watchdog;
  LinearSolver ls;
  NewtonOptions o;
  o.line_search = LineSearch::none;
  o.max_iterations = 6;
  EXPECT_FALSE(solve_newton(none, ls, o, Logger("test")).converged);
  EXPECT_GT(std::abs(none.x_), 1e3);  // full steps run away
  o.line_search = LineSearch::watchdog;
  o.max_iterations = 25;
  auto rep = solve_newton(watchdog, ls, o, Logger("test"));
  ASSERT_TRUE(rep.converged) << rep.failure << rep.history();
  EXPECT_NEAR(watchdog.x_, 0, 1e-9);
  // a full step raising the residual, a second raising it again: back to x = 3, whose step is
  // halved from there
  ASSERT_GE(rep.step_lengths.size(), 3u);
  EXPECT_EQ(rep.step_lengths[0], 1.0);
  EXPECT_GT(rep.residuals[1], rep.residuals[0]);
  EXPECT_LE(rep.step_lengths[1], 0.5);
  EXPECT_LT(rep.residuals[2], rep.residuals[0]);
}
