#include "config/time_grid.hpp"

#include <algorithm>
#include <cmath>

namespace asperity::cfg {

TimeGridSpec time_grid_spec(const YAML::Node& time) {
  TimeGridSpec s;
  s.end = time["end"].as<double>();
  s.step = time["step"].as<double>();
  s.growth = time["step_growth"].as<double>();
  if (time["max_step"]) s.max_step = time["max_step"].as<double>();
  for (const YAML::Node& h : time["hit"]) s.hit.push_back(h.as<double>());
  std::sort(s.hit.begin(), s.hit.end());
  return s;
}

namespace {
// Walks the step times, calling visit(t) for each; stops early when visit returns false.
template <class Visit>
void walk_time_grid(const TimeGridSpec& s, Visit visit) {
  double t = 0, dt = s.step;
  auto hit = s.hit.begin();
  while (t < s.end * (1 - 1e-12)) {
    double next = t + dt;
    while (hit != s.hit.end() && *hit <= t + 1e-9 * dt) ++hit;  // passed (or reached) already
    if (hit != s.hit.end() && *hit < next - 1e-9 * dt) next = *hit;
    if (next > s.end - 1e-9 * dt) next = s.end;
    if (!visit(next)) return;
    t = next;
    dt *= s.growth;
    if (s.max_step > 0) dt = std::min(dt, s.max_step);
  }
}
}  // namespace

long time_step_count(const TimeGridSpec& spec, long cap) {
  long n = 0;
  walk_time_grid(spec, [&](double) { return ++n <= cap; });
  return n;
}

std::vector<double> time_grid(const TimeGridSpec& s) {
  std::vector<double> out;
  walk_time_grid(s, [&](double t) {
    out.push_back(t);
    return true;
  });
  return out;
}

}  // namespace asperity::cfg
