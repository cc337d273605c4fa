#include "fem/newton.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "fem/errors.hpp"

namespace asperity {
namespace {
double norm(std::span<const double> v) {
  double s = 0;
  for (double x : v) s += x * x;
  return std::sqrt(s);
}
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

std::string NewtonReport::history() const {
  std::string s = "  iter  residual     step\n";
  char line[96];
  for (size_t i = 0; i < residuals.size(); ++i) {
    double a = i < step_lengths.size() ? step_lengths[i] : std::nan("");
    std::snprintf(line, sizeof line, "  %4zu  %.4e  %s\n", i, residuals[i],
                  std::isnan(a) ? "" : std::to_string(a).substr(0, 6).c_str());
    s += line;
  }
  return s;
}

NewtonReport solve_newton(NonlinearProblem& problem, LinearSolver& solver,
                          const NewtonOptions& opt, const Logger& log) {
  NewtonReport rep;
  auto t0 = std::chrono::steady_clock::now();
  try {
    problem.assemble(true);
  } catch (const LocalStateError& e) {
    rep.failure = std::string(e.what()) + " in the initial guess of the step (the prescribed "
                  "values of the step alone make the state inadmissible)";
    rep.residuals.push_back(std::numeric_limits<double>::infinity());
    return rep;
  }
  rep.assemble_s += seconds_since(t0);
  double r = norm(problem.residual());
  const double r0 = r;
  rep.residuals.push_back(r);
  std::vector<double> delta(problem.residual().size()), rhs(delta.size());
  auto converged = [&](double res) { return res <= opt.atol || res <= opt.rtol * r0; };
  if (!std::isfinite(r)) {
    rep.failure = "the residual is not finite at the start of the solve";
    return rep;
  }
  std::string last_rejection;  // why the line search last shortened a step
  while (!converged(r)) {
    if (rep.iterations >= opt.max_iterations) {
      rep.failure = "no convergence in " + std::to_string(opt.max_iterations) + " iterations";
      if (!last_rejection.empty())
        rep.failure += " (the line search kept rejecting trial states: " + last_rejection + ")";
      return rep;
    }
    ++rep.iterations;
    auto r_span = problem.residual();
    for (size_t i = 0; i < rhs.size(); ++i) rhs[i] = -r_span[i];
    auto ts = std::chrono::steady_clock::now();
    solver.solve(problem.jacobian(), rhs, delta);
    rep.solve_s += seconds_since(ts);
    double alpha = 1, applied = 0, r_trial = std::numeric_limits<double>::infinity();
    std::string rejected_reason;
    for (int b = 0; b <= opt.max_backtracks; ++b) {
      problem.update(delta, alpha - applied);
      applied = alpha;
      auto ta = std::chrono::steady_clock::now();
      try {
        problem.assemble(true);
        r_trial = norm(problem.residual());
      } catch (const LocalStateError& e) {
        r_trial = std::numeric_limits<double>::infinity();
        rejected_reason = e.what();
        last_rejection = rejected_reason;
      }
      rep.assemble_s += seconds_since(ta);
      bool finite = std::isfinite(r_trial);
      if (finite && (!opt.line_search || r_trial <= (1 - 1e-4 * alpha) * r || converged(r_trial)))
        break;
      if (!opt.line_search && !finite) break;
      alpha *= 0.5;
    }
    if (!std::isfinite(r_trial)) {
      rep.failure = rejected_reason.empty() ? "the residual became NaN or infinite"
                                            : rejected_reason + " for every line-search step";
      rep.residuals.push_back(r_trial);
      rep.step_lengths.push_back(applied);
      return rep;
    }
    r = r_trial;
    rep.residuals.push_back(r);
    rep.step_lengths.push_back(applied);
    if (applied * norm(delta) <= opt.stol * problem.state_norm()) break;
    if (log.enabled(LogLevel::debug)) {
      char buf[128];
      std::snprintf(buf, sizeof buf, "newton %2d: |R| = %.3e  step %.3g  (linear its %d)",
                    rep.iterations, r, applied, solver.last_iterations());
      log.debug(buf);
    }
  }
  rep.converged = true;
  return rep;
}

}  // namespace asperity
