#pragma once
// The step times of a run from the case's `time` section: steps of `step`, growing by
// `step_growth` up to `max_step`, shortened to land exactly on every `hit` time and on `end`.
#include <yaml-cpp/yaml.h>

#include <vector>

namespace asperity::cfg {

struct TimeGridSpec {
  double end = 1, step = 1, growth = 1, max_step = 0;  // max_step 0: no limit
  std::vector<double> hit;
};

TimeGridSpec time_grid_spec(const YAML::Node& time);
// Times t_1 < t_2 < ... < t_n = end (t_0 = 0 is not included).
std::vector<double> time_grid(const TimeGridSpec& spec);
// How many steps time_grid would give, counted up to `cap` (cap + 1 means more).
long time_step_count(const TimeGridSpec& spec, long cap);

}  // namespace asperity::cfg
