#pragma once
// Derived metrics of monitored time series (shared by every solver's run driver).
#include <map>
#include <string>
#include <vector>

namespace asperity::cfg {
class CaseFile;
}

namespace asperity {

struct TimeSeries {
  std::vector<double> t, v;
};

double series_final(const TimeSeries& s);
double series_max(const TimeSeries& s);
double series_min(const TimeSeries& s);
double series_amplitude(const TimeSeries& s);  // (max - min) / 2
// Mean period from upward crossings of the mean value (linear interpolation between samples);
// NaN with fewer than two crossings.
double series_period(const TimeSeries& s);
double series_relative_drift(const TimeSeries& s);  // max |v - v0| / |v0|
// Observed convergence rate between two (h, error) pairs.
double observed_rate(double h_coarse, double e_coarse, double h_fine, double e_fine);

// Final values of the named series and the case's `metrics` section derived from them; list
// metrics (at_times) go into `lists` (skipped when it is null). With `skipped`, a metric that
// cannot be computed (a run that stopped before its time) is left out and its reason listed
// there, instead of stopping at the first.
using ListMetrics = std::map<std::string, std::vector<double>>;
void derive_case_metrics(const cfg::CaseFile& c, const std::vector<std::pair<std::string, const TimeSeries*>>& series,
                         std::map<std::string, double>& metrics, ListMetrics* lists = nullptr,
                         std::vector<std::string>* skipped = nullptr);

// The names a max_abs_expression metric may use: the monitors, their backward rates
// (rate_NAME), the case's curves and t (the parameters are constants of every expression).
std::vector<std::string> expression_metric_variables(const cfg::CaseFile& c, std::vector<std::string> monitors);
// Metrics over several runs of one invocation (spread, median_spread over study variants).
void derive_study_metrics(const cfg::CaseFile& c, std::map<std::string, double>& metrics);

}  // namespace asperity
