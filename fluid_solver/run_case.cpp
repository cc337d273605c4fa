#include "fluid_solver/run_case.hpp"

#include <chrono>
#include <cstdio>
#include <memory>

#include "config/metrics.hpp"
#include "config/step_report.hpp"
#include "config/time_grid.hpp"
#include "fem/errors.hpp"
#include "base/log.hpp"
#include "base/text.hpp"
#include "fluid_solver/coupled_fluid.hpp"
#include "fluid_solver/fluid_case.hpp"
#include "fluid_solver/monitors.hpp"

namespace asperity::fluid {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace

cfg::RunResult simulate_case(const cfg::CaseFile& c, const RunDirectory& dir, const std::string& prefix) {
  Logger log("fluid");
  auto t_start = Clock::now();
  YAML::Node body;
  bool found = false;
  for (const YAML::Node& b : c.root()["bodies"])
    if (b["type"].as<std::string>() == "fluid") {
      if (found) c.fail(b, "the case has two fluid bodies; fluid_solver runs one");
      body = b;
      found = true;
    }
  if (!found) c.fail(c.root()["bodies"], "the case has no fluid body for fluid_solver", "add a body of type fluid");
  std::unique_ptr<FluidField> field;
  try {
    FluidSetup setup = fluid_setup_from_case(c, body);
    for (const EmbeddedBody& b : setup.bodies)
      if (b.driven)
        c.fail(body, "embedded body '" + b.name + "' is the wetted boundary of a solid (fsi interface): "
                     "the scene is coupled", "run it with the orchestrator: orchestrator run CASE");
    field = std::make_unique<FluidField>(std::move(setup));
    field->initialize(0.0);
  } catch (const InputError&) {
    throw;
  } catch (const UserError& e) {
    c.fail(body, e.what());
  }
  FluidField& f = *field;
  std::vector<FluidMonitor> monitors = read_monitors(c, f);
  const YAML::Node time = c.root()["time"];
  const std::vector<double> times = cfg::time_grid(cfg::time_grid_spec(time));
  const int n_steps = int(times.size());
  const int every = c.root()["output"]["every"].as<int>();
  const std::string base = dir.path("results/" + prefix + f.setup().name);
  XdmfWriter writer(base + ".h5", base + ".xdmf", f.mesh(), f.setup().name);
  std::vector<std::string> columns{"t"};
  for (const FluidMonitor& m : monitors) columns.push_back(m.name);
  TimeSeriesWriter csv(dir.path(prefix + "monitors.csv"), columns);
  // Consistent nodal forces on each embedded body's boundary vertices (the coupling data).
  std::vector<std::unique_ptr<TimeSeriesWriter>> nodal_csv;
  for (const EmbeddedBody& b : f.setup().bodies)
    nodal_csv.push_back(std::make_unique<TimeSeriesWriter>(
        dir.path("results/" + prefix + b.name + "_nodal_forces.csv"),
        std::vector<std::string>{"t", "vertex", "x", "y", "fx", "fy"}));
  cfg::RunResult res;
  const cut::CutStatistics& st0 = f.cut_mesh().statistics();
  log.info(prefix + "start: " + std::to_string(f.setup().grid.nx()) + " x " + std::to_string(f.setup().grid.ny()) +
           " grid, " + std::to_string(st0.cut) + " cut cells, " + std::to_string(st0.outside) +
           " outside (not integrated), " + std::to_string(f.n_free_dofs()) + " unknowns, " +
           std::to_string(n_steps) + " step" + (n_steps > 1 ? "s" : ""));
  cfg::StepReporter reporter(log, prefix, n_steps, times.back());
  double assemble_s = 0, solve_s = 0;
  int max_dropped = 0;  // fluid islands dropped (a gap closed) at some step
  for (int s = 1; s <= n_steps; ++s) {
    const double t = times[size_t(s - 1)];
    NewtonReport rep = f.solve_step(t);
    if (!rep.converged) {
      char head[160];
      std::snprintf(head, sizeof head, "fluid '%s': Newton did not converge in step %d (t = %.6g): ",
                    f.setup().name.c_str(), s, t);
      throw UserError(std::string(head) + rep.failure + "\n" + rep.history() +
                      "  hint: reduce time.step, refine the grid where the flow is steep, or check "
                      "the boundary data and units");
    }
    f.accept_step();
    max_dropped = std::max(max_dropped, f.cut_mesh().statistics().dropped_islands);
    res.newton_iterations += rep.iterations;
    assemble_s += rep.assemble_s, solve_s += rep.solve_s;
    std::vector<double> row{t};
    for (FluidMonitor& m : monitors) {
      const double v = monitor_value(m, f);
      m.series.t.push_back(t);
      m.series.v.push_back(v);
      row.push_back(v);
    }
    csv.row(row);
    reporter.step(s, t, rep.iterations);
    if ((every > 0 && s % every == 0) || s == n_steps) {
      writer.write_step(t, f.output_fields());
      for (size_t b = 0; b < f.setup().bodies.size(); ++b) {
        const std::vector<Vec2> F = f.body_nodal_forces(int(b));
        const std::vector<Vec2> X = f.setup().bodies[b].vertices_at(t);
        for (size_t k = 0; k < F.size(); ++k)
          nodal_csv[b]->row({t, double(k), X[k].x(), X[k].y(), F[k].x(), F[k].y()});
      }
    }
  }
  std::vector<std::pair<std::string, const TimeSeries*>> series;
  for (const FluidMonitor& m : monitors) series.emplace_back(m.name, &m.series);
  derive_case_metrics(c, series, res.metrics);
  if (f.setup().exact) {
    const FlowErrors e = f.errors();
    res.metrics["vel_l2_error"] = e.vel_l2;
    res.metrics["vel_h1_error"] = e.vel_h1;
    res.metrics["p_l2_error"] = e.p_l2;
  }
  const cut::CutStatistics& st = f.cut_mesh().statistics();
  res.metrics["cut_cells"] = st.cut;
  res.metrics["outside_cells"] = st.outside;
  res.metrics["smallest_cut_fraction"] = st.smallest_fraction;
  res.metrics["dropped_islands"] = st.dropped_islands;
  res.metrics["dropped_islands_max"] = max_dropped;
  res.metrics["reached_contact"] = max_dropped > 0 ? 1 : 0;
  res.metrics["geometry_s"] = f.geometry_s();
  res.metrics["exposed_nodes"] = f.exposed_nodes();
  res.metrics["topology_rebuilds"] = f.topology_rebuilds();
  res.metrics["recuts"] = f.cut_mesh().n_cuts();
  if (body["condition_estimate"].as<bool>()) res.metrics["condition_number"] = f.condition_number();
  res.metrics["newton_iterations_mean"] = double(res.newton_iterations) / std::max(1, n_steps);
  res.steps = n_steps;
  res.dofs = f.n_free_dofs();
  res.assemble_s = assemble_s;
  res.solve_s = solve_s;
  res.wall_s = since(t_start);
  return res;
}

int fluid_main(int argc, char** argv) {
  cfg::SolverProgram p;
  p.name = "fluid_solver";
  p.tag = "fluid";
  p.what = "the fluid";
  p.simulate = simulate_case;
  p.participant = run_coupled_fluid;
  return cfg::standalone_main(argc, argv, p);
}

}  // namespace asperity::fluid
