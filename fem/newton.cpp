#include "fem/newton.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "base/progress.hpp"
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
// A long solve's live progress lines come at most this often.
constexpr double kLiveEvery_s = 0.25;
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

namespace {
// Trial states of a line search along one Newton step.
struct Trial {
  NonlinearProblem& problem;
  NewtonReport& rep;
  const NewtonOptions& opt;
  std::string rejection;  // why the last inadmissible trial state was rejected
  // Moves the state from `applied` to `alpha` times delta and assembles; the residual norm, or
  // infinity when the trial state is inadmissible.
  double to(std::span<const double> delta, double& applied, double alpha) {
    problem.update(delta, alpha - applied);
    applied = alpha;
    auto ta = std::chrono::steady_clock::now();
    double r;
    try {
      problem.assemble(false);  // the tangent only where a step needs it
      r = norm(problem.residual());
    } catch (const LocalStateError& e) {
      r = std::numeric_limits<double>::infinity();
      rejection = e.what();
    }
    rep.assemble_s += seconds_since(ta);
    return r;
  }
  // From step length alpha on, halves the step while the trial state is inadmissible and, with
  // armijo, while its residual is above (1 - 1e-4 alpha) r_base and not converged.
  template <class Converged>
  double search(std::span<const double> delta, double& applied, double alpha, double r_base, bool armijo,
                const Converged& converged) {
    double r = std::numeric_limits<double>::infinity();
    for (int b = 0; b <= opt.max_backtracks; ++b, alpha *= 0.5) {
      r = to(delta, applied, alpha);
      if (std::isfinite(r) && (!armijo || converged(r) || r <= (1 - 1e-4 * alpha) * r_base)) break;
    }
    return r;
  }
};
}  // namespace

NewtonReport solve_newton(NonlinearProblem& problem, LinearSolver& solver, const NewtonOptions& opt,
                          const Logger& log) {
  NewtonReport rep;
  auto t0 = std::chrono::steady_clock::now();
  // A tangent kept from an earlier solve of the same unknowns may start this one with chord steps.
  const bool chord_start = opt.reuse_jacobian_below > 0 && problem.jacobian_reusable();
  try {
    problem.assemble(!chord_start);
  } catch (const LocalStateError& e) {
    rep.failure = std::string(e.what()) +
                  " in the initial guess of the step (the prescribed "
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
  Trial trial{problem, rep, opt, {}};
  // Watchdog: the full steps taken since the reference state (where the residual was r_ref);
  // undone when one neither beats r_ref nor halves the residual of the step before.
  std::vector<std::pair<std::vector<double>, double>> since_ref;
  double r_ref = r;
  bool fresh = !chord_start;  // the assembled Jacobian belongs to the current state
  bool chord = chord_start;   // the next step reuses the last factorised Jacobian
  // A solve that has run for a second shows its iterations live (the orchestrator's line).
  auto last_live = t0;
  auto log_step = [&](double applied, bool chord_step) {
    if (seconds_since(t0) >= opt.live_after_s && seconds_since(last_live) >= std::min(kLiveEvery_s, opt.live_after_s)) {
      last_live = std::chrono::steady_clock::now();
      char line[256];
      std::snprintf(line, sizeof line,
                    "{\"kind\": \"newton\", \"who\": \"%s\", \"iteration\": %d, \"residual\": %.3e, "
                    "\"initial\": %.3e, \"elapsed\": %.3f}",
                    log.name().c_str(), rep.iterations, r, r0, seconds_since(t0));
      Progress::write(line);
    }
    if (!log.enabled(LogLevel::debug)) return;
    char buf[128];
    std::snprintf(buf, sizeof buf, "newton %2d: |R| = %.3e  step %.3g  (linear its %d%s)", rep.iterations, r, applied,
                  solver.last_iterations(), chord_step ? ", chord" : "");
    log.debug(buf);
  };
  while (!converged(r)) {
    if (rep.iterations >= opt.max_iterations) {
      rep.failure = "no convergence in " + std::to_string(opt.max_iterations) + " iterations";
      if (!trial.rejection.empty())
        rep.failure += " (the line search kept rejecting trial states: " + trial.rejection + ")";
      return rep;
    }
    if (!chord && !fresh) {
      auto ta = std::chrono::steady_clock::now();
      problem.assemble(true);  // the state was admissible for its residual, so it is for this
      rep.assemble_s += seconds_since(ta);
      fresh = true;
    }
    if (fresh) ++rep.jacobians;
    ++rep.iterations;
    auto r_span = problem.residual();
    for (size_t i = 0; i < rhs.size(); ++i) rhs[i] = -r_span[i];
    auto ts = std::chrono::steady_clock::now();
    solver.solve(problem.jacobian(), rhs, delta);  // an unchanged matrix keeps its factors
    rep.solve_s += seconds_since(ts);

    if (chord) {
      double applied = 0;
      const double r_chord = trial.to(delta, applied, 1);
      if (std::isfinite(r_chord) && r_chord < r) {
        const double r_before = r;
        r = r_chord;
        rep.residuals.push_back(r);
        rep.step_lengths.push_back(1);
        fresh = false;
        chord = r <= opt.chord_contraction * r_before;
        // (a small correction from a tangent that no longer contracts says nothing)
        if (chord && norm(delta) <= opt.stol * problem.state_norm()) break;
        log_step(1, true);
        continue;
      }
      // The old tangent no longer leads downhill: back, and a Newton step from a fresh one
      // (assembled at the top of the loop).
      problem.update(delta, -applied);
      fresh = chord = false;
      continue;
    }

    const bool watchdog = opt.line_search == LineSearch::watchdog;
    if (watchdog && since_ref.empty()) r_ref = r;
    double applied = 0;
    double r_trial = trial.search(delta, applied, 1, r, opt.line_search == LineSearch::residual, converged);
    fresh = false;
    if (watchdog && std::isfinite(r_trial)) {
      if (r_trial <= (1 - 1e-4 * applied) * r_ref || converged(r_trial)) {
        since_ref.clear();
      } else if (since_ref.empty() || (r_trial <= 0.5 * r && int(since_ref.size()) < opt.watchdog_steps)) {
        since_ref.emplace_back(delta, applied);  // first rise, or falling fast from a peak
      } else {
        // the full steps did not pay off: back to the reference, backtrack along its step
        problem.update(delta, -applied);
        for (auto it = since_ref.rbegin(); it != since_ref.rend(); ++it) problem.update(it->first, -it->second);
        delta = since_ref.front().first;
        const double first = since_ref.front().second;
        since_ref.clear();
        applied = 0;
        r_trial = trial.search(delta, applied, 0.5 * first, r_ref, true, converged);
      }
    }
    if (!std::isfinite(r_trial)) {
      rep.failure = trial.rejection.empty() ? "the residual became NaN or infinite"
                                            : trial.rejection + " for every line-search step";
      rep.residuals.push_back(r_trial);
      rep.step_lengths.push_back(applied);
      return rep;
    }
    chord = opt.reuse_jacobian_below > 0 && since_ref.empty() && r_trial <= opt.reuse_jacobian_below * r;
    r = r_trial;
    rep.residuals.push_back(r);
    rep.step_lengths.push_back(applied);
    if (applied * norm(delta) <= opt.stol * problem.state_norm()) break;
    log_step(applied, false);
  }
  rep.converged = true;
  return rep;
}

}  // namespace asperity
