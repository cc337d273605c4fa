#include "app/standalone_run.hpp"

#include <chrono>
#include <memory>

#include "app/step_report.hpp"
#include "config/metrics.hpp"
#include "config/time_grid.hpp"

namespace asperity::app {

RunResult run_fields(const cfg::CaseFile& c, const RunDirectory& dir, const std::string& prefix,
                     StandaloneFields& fields, const Logger& log) {
  const auto t_start = std::chrono::steady_clock::now();
  const YAML::Node time = c.root()["time"];
  const std::vector<double> times = cfg::time_grid(cfg::time_grid_spec(time));
  const int n_steps = int(times.size());
  const int every = c.root()["output"]["every"].as<int>();

  RunResult res;
  std::vector<std::unique_ptr<XdmfWriter>> writers;
  const std::vector<std::string> names = fields.output_names();
  for (size_t b = 0; b < names.size(); ++b) {
    const std::string base = dir.path("results/" + prefix + names[b]);
    writers.push_back(std::make_unique<XdmfWriter>(base + ".h5", base + ".xdmf", fields.output_mesh(b), names[b]));
    if (fields.initial_state_is_solution()) writers.back()->write_step(0.0, fields.output_fields(b));
  }
  std::vector<std::string> columns{"t"};
  const std::vector<std::string> monitor_names = fields.monitor_names();
  columns.insert(columns.end(), monitor_names.begin(), monitor_names.end());
  TimeSeriesWriter csv(dir.path(prefix + "monitors.csv"), columns);
  std::vector<TimeSeries> series(monitor_names.size());
  auto record = [&](double t) {
    const std::vector<double> values = fields.monitor_values();
    std::vector<double> row{t};
    for (size_t m = 0; m < values.size(); ++m) {
      series[m].t.push_back(t);
      series[m].v.push_back(values[m]);
      row.push_back(values[m]);
    }
    csv.row(row);
  };
  if (fields.initial_state_is_solution()) record(0.0);
  log.info(prefix + "start: " + fields.describe() + ", " + std::to_string(n_steps) + " step" +
           (n_steps > 1 ? "s" : ""));
  StepReporter reporter(log, prefix, n_steps, times.back());
  SteppingStats stats;
  double t_now = 0;
  for (int s = 1; s <= n_steps; ++s) {
    const double t_new = times[size_t(s - 1)];
    const int its = fields.step(s, t_now, t_new, stats);
    t_now = t_new;
    record(t_new);
    const bool output = (every > 0 && s % every == 0) || s == n_steps;
    fields.after_step(s, t_new, output);
    reporter.step(s, t_new, its);
    if (output)
      for (size_t b = 0; b < writers.size(); ++b) writers[b]->write_step(t_new, fields.output_fields(b));
  }
  res.steps = n_steps;
  res.dofs = fields.dofs();  // at the end: a moving body changes the fluid's
  res.assemble_s = stats.assemble_s;
  res.solve_s = stats.solve_s;
  res.newton_iterations = stats.newton_iterations;
  std::vector<std::pair<std::string, const TimeSeries*>> named;
  for (size_t m = 0; m < series.size(); ++m) named.emplace_back(monitor_names[m], &series[m]);
  derive_case_metrics(c, named, res.metrics, &res.list_metrics);
  fields.finish(res.metrics, stats, n_steps);
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return res;
}

}  // namespace asperity::app
