#include "coupling_lib/binding/progress_observer.hpp"

#include <algorithm>
#include <cstdio>

#include "base/progress.hpp"

namespace asperity::coupling {

std::string progress_line(const IterationEvent& e, int windows_before) {
  std::string res, solves;
  for (const auto& [data, r] : e.residuals) {
    char b[128];
    std::snprintf(b, sizeof b, "%s\"%s\": %.3e", res.empty() ? "" : ", ", data.c_str(), r);
    res += b;
  }
  for (const auto& [who, s] : e.solve_s) {
    char b[128];
    std::snprintf(b, sizeof b, "%s\"%s\": %.6f", solves.empty() ? "" : ", ", who.c_str(), s);
    solves += b;
  }
  std::string line(1024 + res.size() + solves.size(), '\0');
  const int len =
      std::snprintf(line.data(), line.size(),
                    "{\"kind\": \"%s\", \"window\": %d, \"iteration\": %d, \"t\": %.9g, "
                    "\"end\": %.9g, \"converged\": %s, \"residuals\": {%s}, \"solve_s\": {%s}, "
                    "\"acceleration_s\": %.6f, \"wall_s\": %.6f}",
                    e.window_done ? "window" : "iteration", windows_before + e.window, e.iteration, e.t, e.end,
                    e.converged ? "true" : "false", res.c_str(), solves.c_str(), e.acceleration_s, e.wall_s);
  line.resize(size_t(std::max(0, len)));
  return line;
}

void report_progress(Participant& p, int windows_before) {
  p.set_iteration_observer(
      [windows_before](const IterationEvent& e) { Progress::write(progress_line(e, windows_before)); });
}

}  // namespace asperity::coupling
