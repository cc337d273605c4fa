#include "solid_solver/run_case.hpp"

#include <cstdio>
#include <memory>

#include "app/stepped_bodies.hpp"
#include "solid_solver/monitors.hpp"
#include "solid_solver/solid_adapter.hpp"
#include "solid_solver/solid_case.hpp"

namespace asperity::solid {
namespace {

class SolidBodies final : public app::SteppedBodies<SolidField, Monitor> {
 public:
  SolidBodies(const cfg::CaseFile& c, const Logger& log) : SteppedBodies(c, log, "body", "bodies") {
    if (c.root()["bodies"].size() == 0)
      c.fail(c.root(), "the case has no bodies for solid_solver", "add a body of type solid under 'bodies:'");
    for (const YAML::Node& body : c.root()["bodies"]) {
      if (body["type"].as<std::string>() != "solid") continue;  // other fields are not ours
      fields_.push_back(std::make_unique<SolidField>(solid_setup_from_case(c, body)));
    }
    if (fields_.empty()) c.fail(c.root()["bodies"], "the case has no solid body for solid_solver");
    set_up([&](const std::vector<const SolidField*>& views) { return read_monitors(c, views); });
    for (const auto& f : fields_) f->initialize(0.0);
  }

  void finish(std::map<std::string, double>& metrics, const app::SteppingStats& stats, int) override {
    metrics["step_cutbacks"] = stats.cutbacks;
    for (const auto& f : fields_) {
      if (!f->setup().manufactured) continue;
      const ErrorNorms e = f->manufactured_errors();
      const std::string p = fields_.size() > 1 ? f->setup().name + "_" : "";
      metrics[p + "l2_error"] = e.l2;
      metrics[p + "h1_error"] = e.h1;
    }
  }

 private:
  static std::string fmt_ratio(double r) {
    char b[32];
    std::snprintf(b, sizeof b, "%.0e", r);
    return b;
  }
  std::string newton_failure(const SolidField& f, int step, double t, const NewtonReport& rep) const override {
    char head[256];
    std::snprintf(head, sizeof head,
                  "body '%s': Newton did not converge in step %d (t = %.6g): ", f.setup().name.c_str(), step, t);
    const bool inverted = rep.failure.find("inverted") != std::string::npos;
    // The watchdog's full steps ran into a wall and backtracking did no better either
    // (SolidField::solve_step tried both).
    const bool both_searches = rep.failure.find("also with line_search: residual") != std::string::npos;
    // A residual that jumps by many orders in one step: the tangent is (nearly) singular, which
    // in a static run means a rigid motion is free (validation catches a body held in neither
    // direction; a rotation about one held point shows only here).
    const double worst = rep.largest_growth();
    const bool singular = worst > 1e8;
    return std::string(head) + rep.failure + "\n" + rep.history() + "  hint: " +
           (singular ? "the residual grew " + fmt_ratio(worst) +
                           "-fold in one step: the stiffness is (nearly) singular, so a rigid motion is free "
                           "(a rotation about a single held point, or a direction nothing holds): hold body '" +
                           f.setup().name + "' along a boundary or at two points"
            : both_searches ? "neither line search finds its way to the solution from this start: reduce time.step "
                            "(the predictor then starts each step closer), and for a nearly incompressible "
                            "material use element: fbar"
            : inverted     ? "the load step deforms elements past inversion: reduce time.step (smaller "
                             "increments), refine the mesh, or check the loads and their units"
                           : "reduce time.step, raise time.newton.max_iterations, or check the loads");
  }
};

}  // namespace

app::RunResult simulate_case(const cfg::CaseFile& c, const RunDirectory& dir, const std::string& prefix) {
  Logger log("solid");
  SolidBodies bodies(c, log);
  return app::run_fields(c, dir, prefix, bodies, log);
}

int solid_main(int argc, char** argv) {
  return app::program_main(
      argc, argv, {"solid_solver", "solid", "the solid bodies", simulate_case, app::run_participant<SolidAdapter>});
}

}  // namespace asperity::solid
