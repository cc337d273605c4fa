#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "fem/newton.hpp"
#include "fem/petsc.hpp"
#include "temp_path.hpp"

using namespace asperity;

namespace {
// A dense system of n unknowns with a PETSc Jacobian; subclasses evaluate R(x) and dR/dx.
class SmallProblem : public NonlinearProblem {
 public:
  SmallProblem(std::vector<double> x0) : x_(std::move(x0)), r_(x_.size()) {
    ensure_petsc();
    const PetscInt n = PetscInt(x_.size());
    MatCreateSeqAIJ(PETSC_COMM_SELF, n, n, n, nullptr, &J_);
  }
  ~SmallProblem() override { MatDestroy(&J_); }
  void assemble(bool with_jacobian) override {
    std::vector<double> J(x_.size() * x_.size());
    evaluate(r_, J);
    if (!with_jacobian) return;
    std::vector<PetscInt> idx(x_.size());
    for (size_t i = 0; i < idx.size(); ++i) idx[i] = PetscInt(i);
    MatSetValues(J_, PetscInt(idx.size()), idx.data(), PetscInt(idx.size()), idx.data(), J.data(), INSERT_VALUES);
    MatAssemblyBegin(J_, MAT_FINAL_ASSEMBLY);
    MatAssemblyEnd(J_, MAT_FINAL_ASSEMBLY);
  }
  std::span<const double> residual() const override { return r_; }
  Mat jacobian() const override { return J_; }
  void update(std::span<const double> d, double a) override {
    for (size_t i = 0; i < x_.size(); ++i) x_[i] += a * d[i];
  }
  double state_norm() const override {
    double s = 0;
    for (double v : x_) s += v * v;
    return std::sqrt(s);
  }
  std::vector<double> x_, r_;

 private:
  virtual void evaluate(std::vector<double>& r, std::vector<double>& J) const = 0;  // J row-major
  Mat J_;
};

// R(x) = (x0^3 + x1 - c, x1^3 - x0 + 1).
class Cubic : public SmallProblem {
 public:
  explicit Cubic(double c) : SmallProblem({0.5, 0.5}), c_(c) {}

 private:
  void evaluate(std::vector<double>& r, std::vector<double>& J) const override {
    r = {x_[0] * x_[0] * x_[0] + x_[1] - c_, x_[1] * x_[1] * x_[1] - x_[0] + 1};
    J = {3 * x_[0] * x_[0], 1, -1, 3 * x_[1] * x_[1]};
  }
  double c_;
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
class StretchedBeam : public SmallProblem {
 public:
  StretchedBeam(double K, double f) : SmallProblem({0, 0}), K_(K), f_(f) {}

 private:
  void evaluate(std::vector<double>& r, std::vector<double>& J) const override {
    const double u = x_[0], v = x_[1], e = u + 0.5 * v * v;
    r = {K_ * e, K_ * e * v + v - f_};
    J = {K_, K_ * v, K_ * v, K_ * (v * v + e) + 1};
  }
  double K_, f_;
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
class Arctan : public SmallProblem {
 public:
  Arctan() : SmallProblem({3}) {}

 private:
  void evaluate(std::vector<double>& r, std::vector<double>& J) const override {
    r = {std::atan(x_[0])};
    J = {1 / (1 + x_[0] * x_[0])};
  }
};
}  // namespace

TEST(Newton, WatchdogReturnsAndBacktracksWhenFullStepsDiverge) {
  Arctan none, watchdog;
  LinearSolver ls;
  NewtonOptions o;
  o.line_search = LineSearch::none;
  o.max_iterations = 6;
  EXPECT_FALSE(solve_newton(none, ls, o, Logger("test")).converged);
  EXPECT_GT(std::abs(none.x_[0]), 1e3);  // full steps run away
  o.line_search = LineSearch::watchdog;
  o.max_iterations = 25;
  auto rep = solve_newton(watchdog, ls, o, Logger("test"));
  ASSERT_TRUE(rep.converged) << rep.failure << rep.history();
  EXPECT_NEAR(watchdog.x_[0], 0, 1e-9);
  // a full step raising the residual, a second raising it again: back to x = 3, whose step is
  // halved from there
  ASSERT_GE(rep.step_lengths.size(), 3u);
  EXPECT_EQ(rep.step_lengths[0], 1.0);
  EXPECT_GT(rep.residuals[1], rep.residuals[0]);
  EXPECT_LE(rep.step_lengths[1], 0.5);
  EXPECT_LT(rep.residuals[2], rep.residuals[0]);
}

TEST(Newton, ChordStepsReuseTheJacobianNearTheRootAndMeetTheSameTolerances) {
  LinearSolver ls;
  NewtonOptions o;
  o.rtol = 1e-14;
  o.atol = 1e-13;
  Cubic newton(9.0), chord(9.0);
  const NewtonReport full = solve_newton(newton, ls, o, Logger("test"));
  o.reuse_jacobian_below = 0.01;
  const NewtonReport reused = solve_newton(chord, ls, o, Logger("test"));
  ASSERT_TRUE(full.converged && reused.converged) << reused.failure << reused.history();
  EXPECT_EQ(full.jacobians, full.iterations);
  // fewer tangents than steps, and the same root
  EXPECT_LT(reused.jacobians, full.jacobians);
  EXPECT_GT(reused.iterations, reused.jacobians);
  EXPECT_NEAR(chord.x_[0], newton.x_[0], 1e-12);
  EXPECT_NEAR(chord.x_[1], newton.x_[1], 1e-12);
  EXPECT_LE(reused.residuals.back(), 1e-13);
  // every chord step lowered the residual
  for (size_t k = 1; k < reused.residuals.size(); ++k) EXPECT_LT(reused.residuals[k], reused.residuals[k - 1]);
}

namespace {
// R(x) = x^3 - 8 from x = 1: the tangent triples between the start and the root.
class CubeRoot : public SmallProblem {
 public:
  CubeRoot() : SmallProblem({1}) {}

 private:
  void evaluate(std::vector<double>& r, std::vector<double>& J) const override {
    r = {x_[0] * x_[0] * x_[0] - 8};
    J = {3 * x_[0] * x_[0]};
  }
};
}  // namespace

TEST(Newton, AChordStepThatRaisesTheResidualIsUndoneAndRetakenWithAFreshJacobian) {
  // reuse after any decrease: the first (backtracked) step to x = 2.17 lowers |R| from 7 to
  // 2.2; the chord step with the start's tangent 3 lands at 1.43, |R| = 5.1, and is undone.
  CubeRoot p;
  LinearSolver ls;
  NewtonOptions o;
  o.reuse_jacobian_below = 1;
  o.rtol = 1e-14;
  o.atol = 1e-12;
  const NewtonReport rep = solve_newton(p, ls, o, Logger("test"));
  ASSERT_TRUE(rep.converged) << rep.failure << rep.history();
  EXPECT_NEAR(p.x_[0], 2, 1e-12);
  ASSERT_GE(rep.residuals.size(), 3u);
  EXPECT_NEAR(rep.residuals[1], std::abs(std::pow(1 + 7.0 / 6, 3) - 8), 1e-9);
  // the undone step left no trace in the history: the residual falls throughout
  for (size_t k = 1; k < rep.residuals.size(); ++k) EXPECT_LT(rep.residuals[k], rep.residuals[k - 1]);
  EXPECT_GT(rep.iterations, int(rep.residuals.size()) - 1);  // the undone step counted
}

// A solve that runs long shows its iterations live (issue 25, item 8): one progress line per
// iteration once live_after_s has passed, with the residual the report records.
TEST(Newton, ALongSolveShowsItsIterationsAndResidualsLive) {
  const std::string path = test_temp_path("progress.jsonl");
  std::remove(path.c_str());
  setenv("ASPERITY_PROGRESS_FILE", path.c_str(), 1);  // read at the first progress line
  Cubic p(9.0);
  LinearSolver ls;
  NewtonOptions o;
  o.rtol = 1e-14;
  o.atol = 1e-13;
  o.live_after_s = 0;  // "long" from the start
  auto rep = solve_newton(p, ls, o, Logger("block"));
  ASSERT_TRUE(rep.converged) << rep.failure;
  std::ifstream in(path);
  int lines = 0;
  for (std::string l; std::getline(in, l); ++lines) {
    const nlohmann::json j = nlohmann::json::parse(l);
    EXPECT_EQ(j["kind"], "newton");
    EXPECT_EQ(j["who"], "block");
    const int k = j["iteration"];
    ASSERT_LT(size_t(k), rep.residuals.size());
    EXPECT_NEAR(j["residual"].get<double>(), rep.residuals[size_t(k)], 1e-3 * rep.residuals[size_t(k)]);
    EXPECT_EQ(k, lines + 1);
  }
  EXPECT_EQ(lines, rep.iterations);
}
