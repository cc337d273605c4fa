#include "solid_solver/run_case.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>

#include "config/case_schema.hpp"
#include "config/stepping.hpp"
#include "config/time_grid.hpp"
#include "config/metrics.hpp"
#include "config/step_report.hpp"
#include "base/log.hpp"
#include "base/text.hpp"
#include "solid_solver/coupled_body.hpp"
#include "solid_solver/monitors.hpp"
#include "solid_solver/solid_case.hpp"

namespace asperity::solid {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string newton_failure(const SolidField& f, int step, double t, const NewtonReport& rep) {
  char head[256];
  std::snprintf(head, sizeof head, "body '%s': Newton did not converge in step %d (t = %.6g): ",
                f.setup().name.c_str(), step, t);
  bool inverted = rep.failure.find("inverted") != std::string::npos;
  return std::string(head) + rep.failure + "\n" + rep.history() + "  hint: " +
         (inverted ? "the load step deforms elements past inversion: reduce time.step (smaller "
                     "increments), refine the mesh, or check the loads and their units"
                   : "reduce time.step, raise time.newton.max_iterations, or check the loads");
}

}  // namespace

RunResult simulate_case(const cfg::CaseFile& c, const RunDirectory& dir, const std::string& prefix) {
  Logger log("solid");
  auto t_start = Clock::now();
  std::vector<std::unique_ptr<SolidField>> fields;
  if (c.root()["bodies"].size() == 0)
    c.fail(c.root(), "the case has no bodies for solid_solver", "add a body of type solid under 'bodies:'");
  for (const YAML::Node& body : c.root()["bodies"]) {
    if (body["type"].as<std::string>() != "solid") continue;  // other fields are not ours
    fields.push_back(std::make_unique<SolidField>(solid_setup_from_case(c, body)));
  }
  if (fields.empty()) c.fail(c.root()["bodies"], "the case has no solid body for solid_solver");
  std::vector<const SolidField*> views;
  for (const auto& f : fields) views.push_back(f.get());
  std::vector<Monitor> monitors = read_monitors(c, views);
  const YAML::Node time = c.root()["time"];
  const std::vector<double> times = cfg::time_grid(cfg::time_grid_spec(time));
  const int n_steps = int(times.size());
  const int every = c.root()["output"]["every"].as<int>();

  RunResult res;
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
  log.info(prefix + "start: " + std::to_string(fields.size()) + " bod" + (fields.size() > 1 ? "ies" : "y") +
           ", " + std::to_string(res.dofs) + " unknowns, " + std::to_string(n_steps) + " step" +
           (n_steps > 1 ? "s" : ""));
  cfg::StepReporter reporter(log, prefix, n_steps, times.back());
  const int max_cutbacks = time["max_cutbacks"].as<int>();
  cfg::SteppingStats stats;
  std::vector<SolidField*> stepped;
  for (auto& f : fields) stepped.push_back(f.get());
  auto failure = [&](size_t b, int step, double t, const NewtonReport& rep) {
    return newton_failure(*fields[b], step, t, rep);
  };
  double t_now = 0;
  for (int s = 1; s <= n_steps; ++s) {
    const double t_new = times[size_t(s - 1)];
    int its = cfg::advance_fields(stepped, t_now, t_new, s, 0, max_cutbacks, stats, log, failure);
    t_now = t_new;
    record(t_new);
    reporter.step(s, t_new, its);
    bool final_step = s == n_steps;
    if ((every > 0 && s % every == 0) || final_step)
      for (size_t b = 0; b < fields.size(); ++b) writers[b]->write_step(t_new, fields[b]->output_fields());
  }
  res.assemble_s = stats.assemble_s;
  res.solve_s = stats.solve_s;
  res.newton_iterations = stats.newton_iterations;
  const int cutbacks_total = stats.cutbacks;
  res.metrics["step_cutbacks"] = cutbacks_total;
  res.steps = n_steps;
  derive_metrics(c, monitors, res.metrics);
  for (const auto& f : fields) {
    if (!f->setup().manufactured) continue;
    ErrorNorms e = f->manufactured_errors();
    std::string p = fields.size() > 1 ? f->setup().name + "_" : "";
    res.metrics[p + "l2_error"] = e.l2;
    res.metrics[p + "h1_error"] = e.h1;
  }
  res.wall_s = since(t_start);
  return res;
}

int solid_main(int argc, char** argv) {
  cfg::SolverProgram p;
  p.name = "solid_solver";
  p.tag = "solid";
  p.what = "the solid bodies";
  p.simulate = simulate_case;
  p.participant = run_coupled_body;
  return cfg::standalone_main(argc, argv, p);
}

}  // namespace asperity::solid
