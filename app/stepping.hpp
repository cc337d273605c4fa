#pragma once
// Time stepping with step halving, shared by the standalone field drivers. A Field offers
// checkpoint() / restore(), solve_step(t) -> NewtonReport and accept_step().
#include <algorithm>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "base/log.hpp"
#include "fem/errors.hpp"
#include "fem/newton.hpp"

namespace asperity::app {

struct SteppingStats {
  int cutbacks = 0, newton_iterations = 0;
  double assemble_s = 0, solve_s = 0;
};

// Advances every field from t_from to t_to; a failed Newton solve restores all fields and retries
// as two half steps, at most max_cutbacks halvings deep. `failure` words the final error of field
// b. Returns the most Newton iterations any field needed.
template <class Field>
int advance_fields(const std::vector<Field*>& fields, double t_from, double t_to, int step, int depth, int max_cutbacks,
                   SteppingStats& stats, const Logger& log,
                   const std::function<std::string(size_t, int, double, const NewtonReport&)>& failure) {
  std::vector<typename Field::Checkpoint> saved;
  for (Field* f : fields) saved.push_back(f->checkpoint());
  int its = 0;
  for (size_t b = 0; b < fields.size(); ++b) {
    NewtonReport rep = fields[b]->solve_step(t_to);
    stats.assemble_s += rep.assemble_s;
    stats.solve_s += rep.solve_s;
    stats.newton_iterations += rep.iterations;
    if (!rep.converged) {
      if (depth >= max_cutbacks) {
        std::string msg = failure(b, step, t_to, rep);
        if (max_cutbacks > 0)
          msg += "\n  (after " + std::to_string(depth) +
                 " step halvings; time.max_cutbacks = " + std::to_string(max_cutbacks) + ")";
        throw SolverError(msg);
      }
      for (size_t k = 0; k < fields.size(); ++k) fields[k]->restore(saved[k]);
      ++stats.cutbacks;
      char buf[200];
      std::snprintf(buf, sizeof buf, "step %d: Newton failed at t = %.6g (%s); halving the step", step, t_to,
                    rep.failure.substr(0, 80).c_str());
      log.warn(buf);
      const double t_mid = 0.5 * (t_from + t_to);
      int first = advance_fields(fields, t_from, t_mid, step, depth + 1, max_cutbacks, stats, log, failure);
      int second = advance_fields(fields, t_mid, t_to, step, depth + 1, max_cutbacks, stats, log, failure);
      return std::max(first, second);
    }
    its = std::max(its, rep.iterations);
  }
  for (Field* f : fields) f->accept_step();
  return its;
}

}  // namespace asperity::app
