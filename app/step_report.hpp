#pragma once
// Progress of a standalone field run, shared by the solver drivers: one JSON line per step for
// the orchestrator (refinement levels and study variants name their run: the orchestrator shows
// them without counting their steps as the main run's) and a log line at most every two
// seconds, and always at the last step.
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
    {
      const std::string run = prefix_.empty() ? "" : prefix_.substr(0, prefix_.size() - 1);  // "ps8_" -> "ps8"
      char line[320];
      std::snprintf(line, sizeof line,
                    "{\"kind\": \"step\", \"step\": %d, \"steps\": %d, \"t\": %.9g, \"end\": %.9g, \"newton\": %d, "
                    "\"run\": \"%s\"}",
                    s, n_steps_, t, t_end_, newton, run.c_str());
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
