#pragma once
// Progress of a standalone field run, shared by the solver drivers: one JSON line per step for
// the orchestrator (main run only, not refinement levels or variants) and a log line at most
// every two seconds, and always at the last step.
#include <chrono>
#include <cstdio>
#include <string>

#include "base/log.hpp"
#include "base/progress.hpp"

namespace asperity::app {

class StepReporter {
 public:
  StepReporter(const Logger& log, std::string prefix, int n_steps, double t_end)
      : log_(log), prefix_(std::move(prefix)), n_steps_(n_steps), t_end_(t_end) {}

  void step(int s, double t, int newton) {
    if (prefix_.empty()) {
      char line[200];
      std::snprintf(line, sizeof line,
                    "{\"kind\": \"step\", \"step\": %d, \"steps\": %d, \"t\": %.9g, \"end\": %.9g, \"newton\": %d}", s,
                    n_steps_, t, t_end_, newton);
      Progress::write(line);
    }
    if (s == n_steps_ || seconds(last_) > 2.0) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%sstep %d/%d  t = %.4g  newton %d  (%.0f%%, %.1f s)", prefix_.c_str(), s,
                    n_steps_, t, newton, 100.0 * s / n_steps_, seconds(start_));
      log_.info(buf);
      last_ = Clock::now();
    }
  }

 private:
  using Clock = std::chrono::steady_clock;
  static double seconds(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
  const Logger& log_;
  std::string prefix_;
  int n_steps_;
  double t_end_;
  Clock::time_point start_ = Clock::now(), last_ = Clock::now();
};

}  // namespace asperity::app
