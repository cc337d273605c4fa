#include "config/metrics.hpp"

#include "base/text.hpp"
#include "config/case_file.hpp"
#include "config/case_values.hpp"
#include "fem/expression.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace asperity {

double series_final(const TimeSeries& s) { return s.v.empty() ? std::nan("") : s.v.back(); }
double series_max(const TimeSeries& s) {
  return s.v.empty() ? std::nan("") : *std::max_element(s.v.begin(), s.v.end());
}
double series_min(const TimeSeries& s) {
  return s.v.empty() ? std::nan("") : *std::min_element(s.v.begin(), s.v.end());
}
double series_amplitude(const TimeSeries& s) { return 0.5 * (series_max(s) - series_min(s)); }

double series_period(const TimeSeries& s) {
  if (s.v.size() < 3) return std::nan("");
  double mean = std::accumulate(s.v.begin(), s.v.end(), 0.0) / double(s.v.size());
  std::vector<double> up;
  for (size_t i = 1; i < s.v.size(); ++i) {
    double a = s.v[i - 1] - mean, b = s.v[i] - mean;
    if (a < 0 && b >= 0) up.push_back(s.t[i - 1] + (s.t[i] - s.t[i - 1]) * (-a) / (b - a));
  }
  if (up.size() < 2) return std::nan("");
  return (up.back() - up.front()) / double(up.size() - 1);
}

double series_relative_drift(const TimeSeries& s) {
  if (s.v.empty()) return std::nan("");
  double v0 = s.v.front(), d = 0;
  for (double v : s.v) d = std::max(d, std::abs(v - v0));
  return v0 != 0 ? d / std::abs(v0) : std::numeric_limits<double>::infinity();
}

double observed_rate(double h_coarse, double e_coarse, double h_fine, double e_fine) {
  return std::log(e_coarse / e_fine) / std::log(h_coarse / h_fine);
}

}  // namespace asperity

namespace asperity {
namespace {
bool glob_match(const std::string& pattern, const std::string& s);

// A series' value at t, linearly interpolated between its samples.
double value_at(const TimeSeries& s, double t) {
  size_t k = 1;
  while (k + 1 < s.t.size() && s.t[k] < t) ++k;
  if (s.t.size() < 2) return s.v[0];
  const double a = (t - s.t[k - 1]) / (s.t[k] - s.t[k - 1]);
  return (1 - a) * s.v[k - 1] + a * s.v[k];
}
}  // namespace

std::vector<std::string> expression_metric_variables(const cfg::CaseFile& c, std::vector<std::string> monitors) {
  for (size_t i = 0, n = monitors.size(); i < n; ++i) monitors.push_back("rate_" + monitors[i]);
  if (c.root()["curves"])
    for (auto it = c.root()["curves"].begin(); it != c.root()["curves"].end(); ++it)
      monitors.push_back(it->first.as<std::string>());
  monitors.push_back("t");
  return monitors;
}

namespace {
// (v_k - v_{k-1}) / (t_k - t_{k-1}) at the sample t_k = t: with backward Euler, the rate of a
// body's momentum is its discrete inertial force. NaN where the series has no sample at t or no
// sample before it (its first window: skip it with `from`).
double backward_rate(const TimeSeries& s, double t) {
  for (size_t k = 1; k < s.t.size(); ++k)
    if (std::abs(s.t[k] - t) <= 1e-12 * std::max(1.0, std::abs(t)))
      return (s.v[k] - s.v[k - 1]) / (s.t[k] - s.t[k - 1]);
  return std::nan("");
}

// max over the run of |of(monitors, their rates, curves, t)| (/ |reference|): the expression at
// the sample times of the monitor with the most samples (a force balance over every window).
double max_abs_expression(const cfg::CaseFile& c, const YAML::Node& d,
                          const std::vector<std::pair<std::string, const TimeSeries*>>& series,
                          const std::vector<std::string>& names) {
  const std::string name = d["name"].as<std::string>();
  const std::vector<std::string> vars = expression_metric_variables(c, names);
  const Expression e = c.expression(d["of"], vars);
  std::vector<TimeCurve> curves;  // in the order of their names in vars
  if (c.root()["curves"])
    for (auto it = c.root()["curves"].begin(); it != c.root()["curves"].end(); ++it) {
      YAML::Node holder;
      holder["curve"] = it->first.as<std::string>();
      curves.push_back(cfg::curve_from_case(c, holder));
    }
  const TimeSeries* longest = nullptr;
  for (const auto& [n, s] : series)
    if (!longest || s->t.size() > longest->t.size()) longest = s;
  if (!longest || longest->t.empty()) c.fail(d, "metric '" + name + "': the run has no monitored samples");
  const double from = d["from"] ? c.number(d["from"]) : -std::numeric_limits<double>::infinity();
  double m = 0;
  int samples = 0;
  std::vector<double> vals(vars.size());
  for (double t : longest->t) {
    if (t < from - 1e-12) continue;
    ++samples;
    size_t k = 0;
    for (const auto& [n, s] : series) vals[k++] = value_at(*s, t);
    for (const auto& [n, s] : series) vals[k++] = backward_rate(*s, t);
    for (const TimeCurve& cv : curves) vals[k++] = cv(t);
    vals[k] = t;
    const double v = e(std::span<const double>(vals));
    if (!std::isfinite(v)) return std::nan("");  // a value it cannot evaluate fails, never passes
    m = std::max(m, std::abs(v));
  }
  if (samples == 0) c.fail(d, "metric '" + name + "': the run has no samples from t = " + std::to_string(from) + " on");
  return d["reference"] ? m / std::abs(c.number(d["reference"])) : m;
}
}  // namespace

void derive_case_metrics(const cfg::CaseFile& c, const std::vector<std::pair<std::string, const TimeSeries*>>& series,
                         std::map<std::string, double>& metrics, ListMetrics* lists,
                         std::vector<std::string>* skipped) {
  std::vector<std::string> names;
  for (const auto& [name, s] : series) {
    metrics[name] = series_final(*s);
    names.push_back(name);
  }
  // One metric; a run that stopped early (skipped != nullptr) keeps the metrics it can compute.
  auto derive_one = [&](const YAML::Node& d) {
    std::string name = d["name"].as<std::string>(), type = d["type"].as<std::string>();
    std::string of = d["of"].as<std::string>();
    if (type == "spread" || type == "median_spread") return;  // over runs: derive_study_metrics
    if (type == "expression") {
      // `of` is an expression of the metrics defined so far (and the case parameters).
      std::vector<std::string> vars;
      std::vector<double> vals;
      for (const auto& [k, x] : metrics) vars.push_back(k), vals.push_back(x);
      for (const auto& [k, x] : c.parameters()) vars.push_back(k), vals.push_back(x);
      Expression e;
      try {
        e = Expression::parse(of, vars);
      } catch (const ExpressionError& err) {
        c.fail(d["of"], "metric '" + name + "': " + err.what(), "use metrics defined before it and parameters");
      }
      metrics[name] = e(std::span<const double>(vals));
      return;
    }
    if (type == "max_of") {
      double m = -std::numeric_limits<double>::infinity();
      int n = 0;
      for (const auto& [k, x] : metrics)
        if (glob_match(of, k) && k != name) m = std::max(m, x), ++n;
      if (n == 0) c.fail(d["of"], "metric '" + name + "': pattern '" + of + "' matches no metric defined before it");
      metrics[name] = m;
      return;
    }
    if (type == "relative_error") {
      if (!d["reference"]) c.fail(d, "a relative_error metric needs 'reference'");
      auto it = metrics.find(of);
      if (it == metrics.end())
        c.fail(d["of"],
               "metric '" + name + "' refers to '" + of + "', which is not a metric" + did_you_mean(of, names));
      double ref = c.number(d["reference"]);
      metrics[name] = std::abs(it->second - ref) / std::abs(ref);
      return;
    }
    if (type == "max_abs_expression") {
      metrics[name] = max_abs_expression(c, d, series, names);
      return;
    }
    const TimeSeries* mon = nullptr;
    for (const auto& [n, s] : series)
      if (n == of) mon = s;
    if (type == "at_times") {  // a list: a monitor's values, or a case curve's, at `times`
      if (!d["times"] || d["times"].size() == 0) c.fail(d, "an at_times metric needs 'times' (a list)");
      TimeCurve curve;
      const bool is_curve = !mon && c.root()["curves"] && c.root()["curves"][of];
      if (is_curve) {
        YAML::Node holder;
        holder["curve"] = of;
        curve = cfg::curve_from_case(c, holder);
      } else if (!mon) {
        c.fail(d["of"], "metric '" + name + "' refers to '" + of + "', which is neither a monitor nor a curve" +
                            did_you_mean(of, names));
      }
      std::vector<double> values;
      for (const YAML::Node& tn : d["times"]) {
        const double t = c.number(tn);
        if (!is_curve && (t < mon->t.front() - 1e-12 || t > mon->t.back() + 1e-12))
          c.fail(tn, "metric '" + name + "': time " + std::to_string(t) + " is outside the run");
        values.push_back(is_curve ? curve(t) : value_at(*mon, t));
      }
      if (lists) (*lists)[name] = values;
      return;
    }
    if (!mon)
      c.fail(d["of"],
             "metric '" + name + "' refers to monitor '" + of + "', which does not exist" + did_you_mean(of, names),
             "monitors: " + join(names));
    TimeSeries windowed;
    if (d["from"]) {  // only the part of the history after `from` (e.g. the periodic state)
      const double from = c.number(d["from"]);
      for (size_t k = 0; k < mon->t.size(); ++k)
        if (mon->t[k] >= from - 1e-12) windowed.t.push_back(mon->t[k]), windowed.v.push_back(mon->v[k]);
      if (windowed.t.size() < 2) c.fail(d["from"], "metric '" + name + "': fewer than two samples after 'from'");
      mon = &windowed;
    }
    const TimeSeries& s = *mon;
    if (type == "at_time") {
      if (!d["time"]) c.fail(d, "an at_time metric needs 'time'");
      const double t = c.number(d["time"]);
      if (s.t.empty() || t < s.t.front() - 1e-12 || t > s.t.back() + 1e-12)
        c.fail(d["time"], "metric '" + name + "': time " + std::to_string(t) + " is outside the run");
      metrics[name] = value_at(s, t);
      return;
    }
    if (type == "first_time") {
      // The first time the monitor is below (or above) the level, interpolated linearly between
      // the last sample that was not and the first that is; NaN if it never is.
      const bool below = bool(d["below"]);
      if (below == bool(d["above"])) c.fail(d, "a first_time metric needs one of 'below' or 'above'");
      const double level = c.number(below ? d["below"] : d["above"]);
      auto holds = [&](double v) { return below ? v < level : v > level; };
      double t = std::nan("");
      for (size_t k = 0; k < s.v.size() && std::isnan(t); ++k) {
        if (!holds(s.v[k])) continue;
        if (k == 0) t = s.t[0];
        else t = s.t[k - 1] + (s.t[k] - s.t[k - 1]) * (level - s.v[k - 1]) / (s.v[k] - s.v[k - 1]);
      }
      metrics[name] = t;
      return;
    }
    if (type == "roughness") {
      // Largest second difference relative to the range: spikes stand out against a smooth signal.
      double r = 0;
      for (size_t k = 1; k + 1 < s.v.size(); ++k) r = std::max(r, std::abs(s.v[k + 1] - 2 * s.v[k] + s.v[k - 1]));
      const double range = series_max(s) - series_min(s);
      metrics[name] = range > 0 ? r / range : 0.0;
      return;
    }
    if (type == "max_abs") {
      double m = 0;
      for (double v : s.v) m = std::max(m, std::abs(v));
      metrics[name] = s.v.empty() ? std::nan("") : m;
      return;
    }
    metrics[name] = type == "final"       ? series_final(s)
                    : type == "max"       ? series_max(s)
                    : type == "min"       ? series_min(s)
                    : type == "amplitude" ? series_amplitude(s)
                    : type == "period"    ? series_period(s)
                                          : series_relative_drift(s);
  };
  for (const YAML::Node& d : c.root()["metrics"]) {
    if (!skipped) {
      derive_one(d);
      continue;
    }
    try {
      derive_one(d);
    } catch (const UserError& e) {
      skipped->push_back(d["name"].as<std::string>() + ": " + e.what());
    }
  }
}

namespace {
// '*' matches any run of characters.
bool glob_match(const std::string& pattern, const std::string& s) {
  size_t p = 0, i = 0, star = std::string::npos, mark = 0;
  while (i < s.size()) {
    if (p < pattern.size() && pattern[p] == s[i]) ++p, ++i;
    else if (p < pattern.size() && pattern[p] == '*') star = p++, mark = i;
    else if (star != std::string::npos) p = star + 1, i = ++mark;
    else return false;
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}
}  // namespace

void derive_study_metrics(const cfg::CaseFile& c, std::map<std::string, double>& metrics) {
  for (const YAML::Node& d : c.root()["metrics"]) {
    const std::string type = d["type"].as<std::string>();
    if (type != "spread" && type != "median_spread") continue;
    const std::string name = d["name"].as<std::string>(), of = d["of"].as<std::string>();
    std::vector<double> v;
    for (const auto& [k, x] : metrics)
      if (glob_match(of, k)) v.push_back(x);
    if (v.size() < 2)
      c.fail(d["of"],
             "metric '" + name + "': pattern '" + of + "' matches " + std::to_string(v.size()) +
                 " metric(s); a spread needs at least two",
             "run study variants whose metrics it matches");
    std::sort(v.begin(), v.end());
    if (type == "spread") {
      metrics[name] = v.back() / v.front();
      continue;
    }
    const double med = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
    metrics[name] = std::max(v.back() / med, med / v.front());
  }
}

}  // namespace asperity
