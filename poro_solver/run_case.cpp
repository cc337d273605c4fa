#include "poro_solver/run_case.hpp"

#include <chrono>
#include <cstdio>
#include <memory>

#include "config/metrics.hpp"
#include "config/step_report.hpp"
#include "config/stepping.hpp"
#include "config/time_grid.hpp"
#include "base/log.hpp"
#include "poro_solver/coupled_layer.hpp"
#include "poro_solver/monitors.hpp"
#include "poro_solver/poro_case.hpp"
#include "poro_solver/reference_check.hpp"

namespace asperity::poro {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string newton_failure(const PoroField& f, int step, double t, const NewtonReport& rep) {
  char head[256];
  std::snprintf(head, sizeof head, "layer '%s': Newton did not converge in step %d (t = %.6g): ",
                f.setup().name.c_str(), step, t);
  const bool local = rep.failure.find("porosity") != std::string::npos ||
                     rep.failure.find("inverted") != std::string::npos ||
                     rep.failure.find("J phi") != std::string::npos;
  return std::string(head) + rep.failure + "\n" + rep.history() + "  hint: " +
         (local ? "the load squeezes the layer past an admissible state (pores closed or cells "
                  "inverted): reduce the load or time.step, or keep material.eta > 0 so the "
                  "porosity stays positive"
                : "reduce time.step, raise time.newton.max_iterations, or check the loads and units");
}

}  // namespace

cfg::RunResult simulate_case(const cfg::CaseFile& c, const RunDirectory& dir, const std::string& prefix) {
  Logger log("poro");
  auto t_start = Clock::now();
  std::vector<std::unique_ptr<PoroField>> fields;
  std::vector<YAML::Node> bodies;
  for (const YAML::Node& body : c.root()["bodies"]) {
    if (body["type"].as<std::string>() != "poro") continue;
    PoroSetup setup = poro_setup_from_case(c, body);
    try {
      fields.push_back(std::make_unique<PoroField>(std::move(setup)));
    } catch (const InputError&) {
      throw;
    } catch (const UserError& e) {
      c.fail(body, e.what());  // geometry problems found while setting the layer up
    }
    bodies.push_back(body);
  }
  if (fields.empty())
    c.fail(c.root()["bodies"], "the case has no poro layer for poro_solver", "add a body of type poro under 'bodies:'");
  std::vector<const PoroField*> views;
  for (const auto& f : fields) views.push_back(f.get());
  std::vector<Monitor> monitors = read_monitors(c, views);
  const YAML::Node time = c.root()["time"];
  const std::vector<double> times = cfg::time_grid(cfg::time_grid_spec(time));
  std::vector<std::unique_ptr<ReferenceCheck>> references;
  for (size_t b = 0; b < fields.size(); ++b)
    references.push_back(make_reference_check(c, bodies[b], *fields[b], times, dir, prefix));
  const int n_steps = int(times.size());
  const int every = c.root()["output"]["every"].as<int>();

  cfg::RunResult res;
  std::vector<std::unique_ptr<XdmfWriter>> writers;
  for (const auto& f : fields) {
    const std::string base = dir.path("results/" + prefix + f->setup().name);
    writers.push_back(std::make_unique<XdmfWriter>(base + ".h5", base + ".xdmf", f->mesh(), f->setup().name));
    f->initialize(0.0);
    res.dofs += f->n_free_dofs();
    writers.back()->write_step(0.0, f->output_fields());
  }
  std::vector<std::string> columns{"t"};
  for (const Monitor& m : monitors) columns.push_back(m.name);
  TimeSeriesWriter csv(dir.path(prefix + "monitors.csv"), columns);
  auto record = [&](double t) {
    std::vector<double> row{t};
    for (Monitor& m : monitors) {
      double v = monitor_value(m, *fields[size_t(m.body)]);
      m.series.t.push_back(t);
      m.series.v.push_back(v);
      row.push_back(v);
    }
    csv.row(row);
  };
  record(0.0);
  log.info(prefix + "start: " + std::to_string(fields.size()) + " layer" + (fields.size() > 1 ? "s" : "") +
           ", " + std::to_string(res.dofs) + " unknowns, " + std::to_string(n_steps) + " step" +
           (n_steps > 1 ? "s" : ""));
  cfg::StepReporter reporter(log, prefix, n_steps, times.back());
  cfg::SteppingStats stats;
  std::vector<PoroField*> stepped;
  for (auto& f : fields) stepped.push_back(f.get());
  auto failure = [&](size_t b, int step, double t, const NewtonReport& rep) {
    return newton_failure(*fields[b], step, t, rep);
  };
  const int max_cutbacks = time["max_cutbacks"].as<int>();
  double t_now = 0;
  for (int s = 1; s <= n_steps; ++s) {
    const double t_new = times[size_t(s - 1)];
    int its = cfg::advance_fields(stepped, t_now, t_new, s, 0, max_cutbacks, stats, log, failure);
    t_now = t_new;
    record(t_new);
    for (size_t b = 0; b < fields.size(); ++b)
      if (references[b]) references[b]->record(*fields[b], t_new, s);
    reporter.step(s, t_new, its);
    const bool final_step = s == n_steps;
    if ((every > 0 && s % every == 0) || final_step)
      for (size_t b = 0; b < fields.size(); ++b) writers[b]->write_step(t_new, fields[b]->output_fields());
  }
  res.metrics["step_cutbacks"] = stats.cutbacks;
  res.steps = n_steps;
  res.assemble_s = stats.assemble_s;
  res.solve_s = stats.solve_s;
  res.newton_iterations = stats.newton_iterations;
  std::vector<std::pair<std::string, const TimeSeries*>> series;
  for (const Monitor& m : monitors) series.emplace_back(m.name, &m.series);
  derive_case_metrics(c, series, res.metrics);
  for (size_t b = 0; b < fields.size(); ++b) {
    if (references[b]) references[b]->finish(res.metrics);
    if (!fields[b]->setup().manufactured) continue;
    PoroErrors e = fields[b]->manufactured_errors();
    std::string p = fields.size() > 1 ? fields[b]->setup().name + "_" : "";
    res.metrics[p + "d_l2_error"] = e.d_l2;
    res.metrics[p + "d_h1_error"] = e.d_h1;
    res.metrics[p + "v_l2_error"] = e.v_l2;
    res.metrics[p + "p_l2_error"] = e.p_l2;
    res.metrics[p + "p_h1_error"] = e.p_h1;
  }
  res.metrics["newton_iterations_mean"] = double(stats.newton_iterations) / std::max(1, n_steps);
  res.wall_s = since(t_start);
  return res;
}

int poro_main(int argc, char** argv) {
  cfg::SolverProgram p;
  p.name = "poro_solver";
  p.tag = "poro";
  p.what = "the poro layers";
  p.simulate = simulate_case;
  p.participant = run_coupled_layer;
  return cfg::standalone_main(argc, argv, p);
}

}  // namespace asperity::poro
