#include "poro_solver/run_case.hpp"

#include <cstdio>
#include <memory>

#include "app/stepped_bodies.hpp"
#include "config/time_grid.hpp"
#include "poro_solver/monitors.hpp"
#include "poro_solver/poro_adapter.hpp"
#include "poro_solver/poro_case.hpp"
#include "poro_solver/reference_check.hpp"

namespace asperity::poro {
namespace {

class PoroLayers final : public app::SteppedBodies<PoroField, Monitor> {
 public:
  PoroLayers(const cfg::CaseFile& c, const RunDirectory& dir, const std::string& prefix, const Logger& log)
      : SteppedBodies(c, log, "layer", "layers") {
    std::vector<YAML::Node> bodies;
    for (const YAML::Node& body : c.root()["bodies"]) {
      if (body["type"].as<std::string>() != "poro") continue;
      PoroSetup setup = poro_setup_from_case(c, body);
      try {
        fields_.push_back(std::make_unique<PoroField>(std::move(setup)));
      } catch (const InputError&) {
        throw;
      } catch (const UserError& e) {
        c.fail(body, e.what());  // geometry problems found while setting the layer up
      }
      bodies.push_back(body);
    }
    if (fields_.empty())
      c.fail(c.root()["bodies"], "the case has no poro layer for poro_solver",
             "add a body of type poro under 'bodies:'");
    set_up([&](const std::vector<const PoroField*>& views) { return read_monitors(c, views); });
    const std::vector<double> times = cfg::time_grid(cfg::time_grid_spec(c.root()["time"]));
    for (size_t b = 0; b < fields_.size(); ++b)
      references_.push_back(make_reference_check(c, bodies[b], *fields_[b], times, dir, prefix));
    for (const auto& f : fields_) f->initialize(0.0);
  }

  void after_step(int s, double t, bool) override {
    for (size_t b = 0; b < fields_.size(); ++b)
      if (references_[b]) references_[b]->record(*fields_[b], t, s);
  }
  void finish(std::map<std::string, double>& metrics, const app::SteppingStats& stats, int n_steps) override {
    metrics["step_cutbacks"] = stats.cutbacks;
    for (size_t b = 0; b < fields_.size(); ++b) {
      if (references_[b]) references_[b]->finish(metrics);
      if (!fields_[b]->setup().manufactured) continue;
      const PoroErrors e = fields_[b]->manufactured_errors();
      const std::string p = fields_.size() > 1 ? fields_[b]->setup().name + "_" : "";
      metrics[p + "d_l2_error"] = e.d_l2;
      metrics[p + "d_h1_error"] = e.d_h1;
      metrics[p + "v_l2_error"] = e.v_l2;
      metrics[p + "p_l2_error"] = e.p_l2;
      metrics[p + "p_h1_error"] = e.p_h1;
    }
    metrics["newton_iterations_mean"] = double(stats.newton_iterations) / std::max(1, n_steps);
  }

 private:
  std::string newton_failure(const PoroField& f, int step, double t, const NewtonReport& rep) const override {
    char head[256];
    std::snprintf(head, sizeof head,
                  "layer '%s': Newton did not converge in step %d (t = %.6g): ", f.setup().name.c_str(), step, t);
    const bool local = rep.failure.find("porosity") != std::string::npos ||
                       rep.failure.find("inverted") != std::string::npos ||
                       rep.failure.find("J phi") != std::string::npos;
    // A residual that jumps by many orders (or to infinity) in one step: a singular tangent, in a
    // static run a free rigid motion of the skeleton (validation catches a layer held in neither
    // direction; a rotation about one held point shows only here).
    const bool singular = rep.largest_growth() > 1e8;
    return std::string(head) + rep.failure + "\n" + rep.history() + "  hint: " +
           (singular ? "the first Newton step ran far away (the residual grew more than 1e8-fold): the stiffness is "
                       "(nearly) singular, so a rigid motion of the skeleton is free (a rotation about a single "
                       "held point, or a direction nothing holds): hold layer '" +
                           f.setup().name + "' along a boundary or at two points"
            : local ? "the load squeezes the layer past an admissible state (pores closed or cells "
                    "inverted): reduce the load or time.step, or keep material.eta > 0 so the "
                    "porosity stays positive"
                  : "reduce time.step, raise time.newton.max_iterations, or check the loads and units");
  }

  std::vector<std::unique_ptr<ReferenceCheck>> references_;
};

}  // namespace

app::RunResult simulate_case(const cfg::CaseFile& c, const RunDirectory& dir, const std::string& prefix) {
  Logger log("poro");
  PoroLayers layers(c, dir, prefix, log);
  return app::run_fields(c, dir, prefix, layers, log);
}

int poro_main(int argc, char** argv) {
  return app::program_main(
      argc, argv, {"poro_solver", "poro", "the poro layers", simulate_case, app::run_participant<PoroAdapter>});
}

}  // namespace asperity::poro
