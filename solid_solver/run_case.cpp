#include "solid_solver/run_case.hpp"

#include <cstdio>
#include <memory>

#include "app/standalone_run.hpp"
#include "solid_solver/monitors.hpp"
#include "solid_solver/solid_adapter.hpp"
#include "solid_solver/solid_case.hpp"

namespace asperity::solid {
namespace {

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

class SolidBodies final : public app::StandaloneFields {
 public:
  SolidBodies(const cfg::CaseFile& c, const Logger& log) : log_(log) {
    if (c.root()["bodies"].size() == 0)
      c.fail(c.root(), "the case has no bodies for solid_solver", "add a body of type solid under 'bodies:'");
    for (const YAML::Node& body : c.root()["bodies"]) {
      if (body["type"].as<std::string>() != "solid") continue;  // other fields are not ours
      fields_.push_back(std::make_unique<SolidField>(solid_setup_from_case(c, body)));
    }
    if (fields_.empty()) c.fail(c.root()["bodies"], "the case has no solid body for solid_solver");
    std::vector<const SolidField*> views;
    for (const auto& f : fields_) views.push_back(f.get()), stepped_.push_back(f.get());
    monitors_ = read_monitors(c, views);
    max_cutbacks_ = c.root()["time"]["max_cutbacks"].as<int>();
    for (const auto& f : fields_) f->initialize(0.0);
  }

  std::vector<std::string> output_names() const override {
    std::vector<std::string> n;
    for (const auto& f : fields_) n.push_back(f->setup().name);
    return n;
  }
  const Mesh<2>& output_mesh(size_t b) const override { return fields_[b]->mesh(); }
  std::vector<OutputField> output_fields(size_t b) const override { return fields_[b]->output_fields(); }
  long dofs() const override {
    long n = 0;
    for (const auto& f : fields_) n += f->n_free_dofs();
    return n;
  }
  std::string describe() const override {
    return std::to_string(fields_.size()) + " bod" + (fields_.size() > 1 ? "ies" : "y") + ", " +
           std::to_string(dofs()) + " unknowns";
  }
  int step(int s, double t_from, double t_to, app::SteppingStats& stats) override {
    auto failure = [&](size_t b, int step, double t, const NewtonReport& rep) {
      return newton_failure(*fields_[b], step, t, rep);
    };
    return app::advance_fields(stepped_, t_from, t_to, s, 0, max_cutbacks_, stats, log_, failure);
  }
  std::vector<std::string> monitor_names() const override { return solid::monitor_names(monitors_); }
  std::vector<double> monitor_values() const override {
    std::vector<double> v;
    for (const Monitor& m : monitors_) v.push_back(monitor_value(m, *fields_[size_t(m.spec.body_index)]));
    return v;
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
  const Logger& log_;
  std::vector<std::unique_ptr<SolidField>> fields_;
  std::vector<SolidField*> stepped_;
  std::vector<Monitor> monitors_;
  int max_cutbacks_ = 0;
};

}  // namespace

app::RunResult simulate_case(const cfg::CaseFile& c, const RunDirectory& dir, const std::string& prefix) {
  Logger log("solid");
  SolidBodies bodies(c, log);
  return app::run_fields(c, dir, prefix, bodies, log);
}

int solid_main(int argc, char** argv) {
  app::SolverProgram p;
  p.name = "solid_solver";
  p.tag = "solid";
  p.what = "the solid bodies";
  p.simulate = simulate_case;
  p.participant = app::run_participant<SolidAdapter>;
  return app::program_main(argc, argv, p);
}

}  // namespace asperity::solid
