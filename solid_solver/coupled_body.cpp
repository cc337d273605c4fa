#include "solid_solver/coupled_body.hpp"

#include <chrono>
#include <iostream>

#include "config/case_schema.hpp"
#include "coupling_lib/binding/body_loop.hpp"
#include "coupling_lib/binding/case_config.hpp"
#include "coupling_lib/core/participant.hpp"
#include "coupling_lib/binding/restart_files.hpp"
#include "base/log.hpp"
#include "base/text.hpp"
#include "solid_solver/monitors.hpp"
#include "solid_solver/solid_case.hpp"
#include "coupling_lib/binding/progress_observer.hpp"

namespace asperity::solid {
using coupling::BodyBinding;

int run_coupled_body(const std::string& case_path, const std::vector<std::string>& overrides,
                     const std::string& name, const std::string& report) {
  Logger log("solid:" + name);
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<coupling::Participant> participant;
  try {
    cfg::CaseFile c = cfg::CaseFile::load(case_path, overrides, cfg::case_schema());
    const coupling::CouplingConfig config = coupling::coupling_config_from_case(c);
    const YAML::Node body = coupling::case_body(c, name, "solid", "solid body");
    SolidSetup setup = solid_setup_from_case(c, body);
    std::vector<BodyBinding> bindings = coupling::body_bindings(c, config, name);
    for (const auto& b : bindings)
      if (b.read && b.quantity == "displacement") setup.coupled_dirichlet.push_back(b.boundary);
    setup.name = name;
    SolidField field(std::move(setup));
    participant = std::make_unique<coupling::Participant>(name, config);
    coupling::report_progress(*participant);
    coupling::Participant& p = *participant;
    coupling::set_owned_meshes(p, c, config, name, field.mesh());
    field.initialize(config.start_time);
    coupling::RestartFiles restart(c, name);
    const std::optional<StateFile> state = restart.restart_state();
    if (state) field.load_state(*state);
    auto read = [&](const BodyBinding& b, const std::vector<double>& mine) {
      if (b.quantity == "displacement") field.set_interface_displacements(b.boundary, mine);
      else if (b.quantity == "force") field.set_interface_forces(b.boundary, mine);
      else throw UserError("solid_solver cannot read '" + b.quantity + "' (data '" + b.data + "')");
    };
    auto write = [&](const BodyBinding& b) {
      if (b.quantity == "displacement") return field.interface_displacements(b.boundary);
      if (b.quantity == "position") return field.interface_positions(b.boundary);
      if (b.quantity == "velocity") return field.interface_velocities(b.boundary);
      if (b.quantity == "force") {
        // The force this body exerts on its neighbour: minus what its supports exert on it.
        std::vector<double> f = field.interface_reactions(b.boundary);
        for (double& v : f) v = -v;
        return f;
      }
      throw UserError("solid_solver cannot write '" + b.quantity + "' (data '" + b.data + "')");
    };
    if (state) {
      // A restart: the peers start from this body's restored interface, its initial data (on the
      // meshes it owns, known before initialize).
      std::vector<BodyBinding> own;
      for (const BodyBinding& b : bindings)
        if (!b.read && config.mesh_config(b.mesh).owner == name) own.push_back(b);
      coupling::match_nodes(own, p, field.mesh(), name);
      for (const BodyBinding& b : own) coupling::write_binding(p, b, write(b));
    }
    p.initialize();
    coupling::match_nodes(bindings, p, field.mesh(), name);
    std::vector<Monitor> monitors = read_monitors(c, {&field}, true);
    std::unique_ptr<XdmfWriter> out = coupling::run_dir_writer(name, field.mesh());
    if (out) out->write_step(field.time(), field.output_fields());
    const double step = c.root()["time"]["step"].as<double>();
    std::vector<std::string> monitor_names;
    for (const Monitor& m : monitors) monitor_names.push_back(m.name);
    coupling::MonitorLog mlog(name, monitor_names);
    auto values = [&] {
      std::vector<double> v;
      for (const Monitor& m : monitors) v.push_back(monitor_value(m, field));
      return v;
    };
    auto on_window = [&] {
      mlog.window(field.time(), values());
      if (out) out->write_step(field.time(), field.output_fields());
      restart.window_done(field, !p.is_coupling_ongoing());
    };
    auto on_iteration = [&](int w, int i) { mlog.iteration(w, i, p.time() + p.max_time_step_size(), values()); };
    const int newton = restart.keep_state_on_failure(field, [&] {
      return coupling::couple_body(p, field, bindings, step, "body '" + name + "'", read, write, on_window, on_iteration);
    });
    p.finalize();
    std::map<std::string, double> extra = {{"dofs", field.n_free_dofs()}, {"newton_iterations", newton}};
    coupling::write_body_report(report, p, name,
                                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), extra);
    return 0;
  } catch (const std::exception& e) {
    if (participant) participant->abort(e.what());
    std::cerr << "solid_solver (" << name << "): error: " << e.what() << "\n";
    return dynamic_cast<const InputError*>(&e) ? 2 : 1;
  }
}

}  // namespace asperity::solid
