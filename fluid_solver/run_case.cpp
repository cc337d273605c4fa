#include "fluid_solver/run_case.hpp"

#include <cstdio>
#include <memory>

#include "app/standalone_run.hpp"
#include "fem/errors.hpp"
#include "fluid_solver/fluid_adapter.hpp"
#include "fluid_solver/fluid_case.hpp"
#include "fluid_solver/monitors.hpp"

namespace asperity::fluid {
namespace {

YAML::Node the_fluid_body(const cfg::CaseFile& c) {
  YAML::Node body;
  bool found = false;
  for (const YAML::Node& b : c.root()["bodies"])
    if (b["type"].as<std::string>() == "fluid") {
      if (found) c.fail(b, "the case has two fluid bodies; fluid_solver runs one");
      body = b;
      found = true;
    }
  if (!found) c.fail(c.root()["bodies"], "the case has no fluid body for fluid_solver", "add a body of type fluid");
  return body;
}

class StandaloneFluid final : public app::StandaloneFields {
 public:
  StandaloneFluid(const cfg::CaseFile& c, const RunDirectory& dir, const std::string& prefix)
      : body_(the_fluid_body(c)) {
    try {
      FluidSetup setup = fluid_setup_from_case(c, body_);
      for (const EmbeddedBody& b : setup.bodies)
        if (b.driven)
          c.fail(body_,
                 "embedded body '" + b.name +
                     "' is the wetted boundary of a solid (fsi interface): "
                     "the scene is coupled",
                 "run it with the orchestrator: orchestrator run CASE");
      field_ = std::make_unique<FluidField>(std::move(setup));
      field_->initialize(0.0);
    } catch (const InputError&) {
      throw;
    } catch (const UserError& e) {
      c.fail(body_, e.what());
    }
    monitors_ = read_monitors(c, *field_);
    // Consistent nodal forces on each embedded body's boundary vertices (the coupling data).
    for (const EmbeddedBody& b : field_->setup().bodies)
      nodal_csv_.push_back(
          std::make_unique<TimeSeriesWriter>(dir.path("results/" + prefix + b.name + "_nodal_forces.csv"),
                                             std::vector<std::string>{"t", "vertex", "x", "y", "fx", "fy"}));
  }

  bool initial_state_is_solution() const override { return false; }
  std::vector<std::string> output_names() const override { return {field_->setup().name}; }
  const Mesh<2>& output_mesh(size_t) const override { return field_->mesh(); }
  std::vector<OutputField> output_fields(size_t) const override { return field_->output_fields(); }
  long dofs() const override { return field_->n_free_dofs(); }
  std::string describe() const override {
    const cut::CutStatistics& st = field_->cut_mesh().statistics();
    return std::to_string(field_->setup().grid.nx()) + " x " + std::to_string(field_->setup().grid.ny()) + " grid, " +
           std::to_string(st.cut) + " cut cells, " + std::to_string(st.outside) + " outside (not integrated), " +
           std::to_string(field_->n_free_dofs()) + " unknowns";
  }
  int step(int s, double, double t, app::SteppingStats& stats) override {
    const NewtonReport rep = field_->solve_step(t);
    if (!rep.converged) {
      char head[160];
      std::snprintf(head, sizeof head,
                    "fluid '%s': Newton did not converge in step %d (t = %.6g): ", field_->setup().name.c_str(), s, t);
      // A steady solve has no step to reduce: it needs a better start or more iterations.
      std::string hint =
          field_->setup().steady
              ? "  hint: Newton found no way from its start to this steady flow: reach it in smaller load "
                "steps (time.mode: static, the inflow or load on a curve, a smaller time.step), raise "
                "time.newton.max_iterations, refine the grid where the flow is steep, or check the boundary "
                "data and units"
              : "  hint: reduce time.step, refine the grid where the flow is steep, or check "
                "the boundary data and units";
      // A water-like fluid at rest: the pressure stabilisation's h^3/mu weight drives a spurious
      // flow of cell Reynolds number ~1e3 (docs/fluid.md, "Water-like fluids at rest").
      const kernels::Flow& fl = field_->setup().flow;
      if (field_->setup().steady && fl.rho / fl.mu >= 1e5 && field_->setup().stabilisation.grad_div == 0) {
        char water[300];
        std::snprintf(water, sizeof water,
                      "\n  hint: rho/mu = %.3g: for a water-like fluid at rest or slow, set "
                      "stabilisation.grad_div to about 1e3 ... 1e4 mu (docs/fluid.md, \"Water-like fluids at rest\")",
                      fl.rho / fl.mu);
        hint += water;
      }
      throw UserError(std::string(head) + rep.failure + "\n" + rep.history() + hint);
    }
    field_->accept_step();
    max_dropped_ = std::max(max_dropped_, field_->cut_mesh().statistics().dropped_islands);
    stats.newton_iterations += rep.iterations;
    stats.assemble_s += rep.assemble_s;
    stats.solve_s += rep.solve_s;
    return rep.iterations;
  }
  std::vector<std::string> monitor_names() const override { return fluid::monitor_names(monitors_); }
  std::vector<double> monitor_values() const override {
    std::vector<double> v;
    for (const FluidMonitor& m : monitors_) v.push_back(monitor_value(m, *field_));
    return v;
  }
  void after_step(int, double t, bool output) override {
    if (!output) return;
    for (size_t b = 0; b < field_->setup().bodies.size(); ++b) {
      const std::vector<Vec2> F = field_->body_nodal_forces(int(b));
      const std::vector<Vec2> X = field_->setup().bodies[b].vertices_at(t);
      for (size_t k = 0; k < F.size(); ++k) nodal_csv_[b]->row({t, double(k), X[k].x(), X[k].y(), F[k].x(), F[k].y()});
    }
  }
  void finish(std::map<std::string, double>& metrics, const app::SteppingStats& stats, int n_steps) override {
    const FluidField& f = *field_;
    if (f.setup().exact) {
      const FlowErrors e = f.errors();
      metrics["vel_l2_error"] = e.vel_l2;
      metrics["vel_h1_error"] = e.vel_h1;
      metrics["p_l2_error"] = e.p_l2;
    }
    const cut::CutStatistics& st = f.cut_mesh().statistics();
    metrics["cut_cells"] = st.cut;
    metrics["outside_cells"] = st.outside;
    metrics["smallest_cut_fraction"] = st.smallest_fraction;
    metrics["dropped_islands"] = st.dropped_islands;
    metrics["dropped_islands_max"] = max_dropped_;
    metrics["reached_contact"] = max_dropped_ > 0 ? 1 : 0;
    metrics["geometry_s"] = f.geometry_s();
    metrics["exposed_nodes"] = f.exposed_nodes();
    metrics["topology_rebuilds"] = f.topology_rebuilds();
    metrics["recuts"] = f.cut_mesh().n_cuts();
    if (body_["condition_estimate"].as<bool>()) metrics["condition_number"] = field_->condition_number();
    metrics["newton_iterations_mean"] = double(stats.newton_iterations) / std::max(1, n_steps);
  }

 private:
  YAML::Node body_;
  std::unique_ptr<FluidField> field_;
  std::vector<FluidMonitor> monitors_;
  std::vector<std::unique_ptr<TimeSeriesWriter>> nodal_csv_;
  int max_dropped_ = 0;  // fluid islands dropped (a gap closed) at some step
};

}  // namespace

app::RunResult simulate_case(const cfg::CaseFile& c, const RunDirectory& dir, const std::string& prefix) {
  Logger log("fluid");
  StandaloneFluid fluid(c, dir, prefix);
  return app::run_fields(c, dir, prefix, fluid, log);
}

int fluid_main(int argc, char** argv) {
  return app::program_main(argc, argv,
                           {"fluid_solver", "fluid", "the fluid", simulate_case, app::run_participant<FluidAdapter>});
}

}  // namespace asperity::fluid
