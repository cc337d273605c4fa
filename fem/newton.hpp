#pragma once
// Newton's method with a backtracking line search for problems that assemble their own residual
// and Jacobian over the free unknowns.
#include <petscmat.h>

#include <algorithm>
#include <span>
#include <string>
#include <vector>

#include "base/log.hpp"
#include "fem/linear_solver.hpp"

namespace asperity {

class NonlinearProblem {
 public:
  virtual ~NonlinearProblem() = default;
  // Assembles the residual (and the Jacobian if asked) at the current state. May throw
  // InvertedElementError, which the line search treats as a rejected step.
  virtual void assemble(bool with_jacobian) = 0;
  virtual std::span<const double> residual() const = 0;
  virtual Mat jacobian() const = 0;
  // state += alpha * (the free-unknown increment delta, expanded to the full state)
  virtual void update(std::span<const double> delta, double alpha) = 0;
  // Norm of the free unknowns (for the increment test).
  virtual double state_norm() const = 0;
  // Whether jacobian() still holds a tangent assembled for the same unknowns (at an earlier
  // state): then a solve may start with chord steps on it and its factors.
  virtual bool jacobian_reusable() const { return false; }
};

// How a Newton step is shortened. residual: backtrack until the residual norm falls. watchdog
// (after Chamberlain et al. 1982): a full step may raise the residual; the full steps after it are
// kept while each halves the residual of the one before, until one is below the residual where
// they started. A step that does neither sends the state back there, and the first step is
// backtracked. A slender body's first, linear, step raises its residual norm through the axial
// forces of the stretched fibres (CSM1: 0.4 -> 5200 -> 201 -> 0.39 -> converged), and the plain
// residual test then crawls in steps of 1e-3. none: full steps. Every mode shortens a step whose
// trial state is inadmissible (an inverted element).
enum class LineSearch { none, residual, watchdog };

struct NewtonOptions {
  int max_iterations = 25;
  double rtol = 1e-10;  // on the residual norm relative to the first one of the solve
  double atol = 1e-12;  // absolute residual norm
  // ... or the Newton correction is below stol * |state|: reached when the residual sits at its
  // round-off floor (stiff materials), where a residual test alone would never pass.
  double stol = 1e-12;
  int max_backtracks = 10;
  LineSearch line_search = LineSearch::residual;
  int watchdog_steps = 8;  // at most this many full steps above the starting residual
  // Chord steps: after a step with a fresh Jacobian lowered the residual norm below this fraction
  // of the one before, the next steps reuse that Jacobian (and its factorisation) while each
  // lowers the residual below `chord_contraction` times the one before; 0 = a fresh Jacobian every step.
  // Near the solution a chord step costs a residual and a back-substitution, a Newton step an
  // assembled tangent and a factorisation; the converged state meets the same tolerances.
  double reuse_jacobian_below = 0;
  double chord_contraction = 0.1;
  // A solve running longer than this shows its iterations and residuals live (progress lines
  // for the orchestrator's display, at most four a second).
  double live_after_s = 1.0;
};

struct NewtonReport {
  bool converged = false;
  int iterations = 0;
  int jacobians = 0;              // tangents assembled (and factorised): iterations minus the chord steps
  std::vector<double> residuals;  // norm before each iteration and at the end
  std::vector<double> step_lengths;
  std::string failure;  // why it stopped, if not converged
  double assemble_s = 0, solve_s = 0;
  std::string history() const;  // table for error messages and logs
  // The largest residual over the first: 1e8 and more means a (nearly) singular tangent, in a
  // static run a free rigid motion.
  double largest_growth() const {
    double g = 0;
    if (!residuals.empty() && residuals.front() > 0)
      for (double r : residuals) g = std::max(g, r / residuals.front());
    return g;
  }
};

NewtonReport solve_newton(NonlinearProblem& problem, LinearSolver& solver, const NewtonOptions& options,
                          const Logger& log);

}  // namespace asperity
