#include "poro_solver/coupled_layer.hpp"

#include <chrono>
#include <iostream>

#include "config/case_schema.hpp"
#include "coupling_lib/binding/body_loop.hpp"
#include "coupling_lib/binding/case_config.hpp"
#include "base/log.hpp"
#include "base/text.hpp"
#include "poro_solver/monitors.hpp"
#include "poro_solver/poro_case.hpp"
#include "coupling_lib/binding/progress_observer.hpp"

namespace asperity::poro {
using coupling::BodyBinding;

namespace {
// Nodal values of the boundary's nodes, `nc` per node.
std::vector<double> boundary_values(const PoroField& f, const std::string& boundary, const std::string& q) {
  std::vector<double> out;
  const auto nodes = f.mesh().boundary_nodes(boundary);
  PoroField::Projected pr;
  if (q == "seepage" || q == "porosity" || q == "permeability") pr = f.projected();
  for (int n : nodes) {
    const size_t k = size_t(n);
    if (q == "position") {
      Vec2 x = f.mesh().nodes[k] + f.nodal_displacement(n);
      out.insert(out.end(), {x.x(), x.y()});
    } else if (q == "displacement") {
      Vec2 d = f.nodal_displacement(n);
      out.insert(out.end(), {d.x(), d.y()});
    } else if (q == "velocity") {
      Vec2 v = f.nodal_skeleton_velocity(n);
      out.insert(out.end(), {v.x(), v.y()});
    } else if (q == "seepage") {
      out.insert(out.end(), {pr.seepage[2 * k], pr.seepage[2 * k + 1]});
    } else if (q == "porosity") {
      out.push_back(pr.porosity[k]);
    } else if (q == "permeability") {
      out.push_back(pr.permeability[k]);
    } else if (q == "pressure") {
      out.push_back(f.nodal_pressure(n));
    } else {
      throw UserError("poro_solver cannot write '" + q + "'");
    }
  }
  return out;
}
}  // namespace

int run_coupled_layer(const std::string& case_path, const std::vector<std::string>& overrides,
                      const std::string& name, const std::string& report) {
  Logger log("poro:" + name);
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<coupling::Participant> participant;
  try {
    cfg::CaseFile c = cfg::CaseFile::load(case_path, overrides, cfg::case_schema());
    const coupling::CouplingConfig config = coupling::coupling_config_from_case(c);
    const YAML::Node body = coupling::case_body(c, name, "poro", "poro layer");
    PoroSetup setup = poro_setup_from_case(c, body);
    std::vector<BodyBinding> bindings = coupling::body_bindings(c, config, name);
    for (const auto& b : bindings)
      if (b.read && b.quantity == "displacement") setup.coupled_dirichlet.push_back(b.boundary);
    setup.name = name;
    PoroField field(std::move(setup));
    participant = std::make_unique<coupling::Participant>(name, config);
    coupling::report_progress(*participant);
    coupling::Participant& p = *participant;
    coupling::set_owned_meshes(p, c, config, name, field.mesh());
    p.initialize();
    coupling::match_nodes(bindings, p, field.mesh(), name);
    std::vector<Monitor> monitors = read_monitors(c, {&field});
    std::unique_ptr<XdmfWriter> out = coupling::run_dir_writer(name, field.mesh());
    field.initialize(0);
    if (out) out->write_step(0, field.output_fields());
    auto read = [&](const BodyBinding& b, const std::vector<double>& mine) {
      if (b.quantity == "displacement") field.set_interface_displacements(b.boundary, mine);
      else if (b.quantity == "force") field.set_interface_forces(b.boundary, b.data, PoroField::Phase::skeleton, mine);
      else if (b.quantity == "fluid_force") field.set_interface_forces(b.boundary, b.data, PoroField::Phase::fluid, mine);
      else if (b.quantity == "active") field.set_contact_flags(b.boundary, mine);
      else throw UserError("poro_solver cannot read '" + b.quantity + "' (data '" + b.data + "')");
    };
    auto write = [&](const BodyBinding& b) {
      if (b.quantity == "force") {
        std::vector<double> f = field.interface_reactions(b.boundary);  // what its supports exert
        for (double& v : f) v = -v;
        return f;
      }
      return boundary_values(field, b.boundary, b.quantity);
    };
    auto on_window = [&] {
      for (Monitor& m : monitors) {
        m.series.t.push_back(field.time());
        m.series.v.push_back(monitor_value(m, field));
      }
      if (out) out->write_step(field.time(), field.output_fields());
    };
    const double step = c.root()["time"]["step"].as<double>();
    const int newton = coupling::couple_body(p, field, bindings, step, "layer '" + name + "'", read, write, on_window);
    p.finalize();
    std::map<std::string, double> extra = {{"dofs", field.n_free_dofs()}, {"newton_iterations", newton}};
    for (const Monitor& m : monitors) extra[m.name] = series_final(m.series);
    coupling::write_body_report(report, p, name,
                                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), extra);
    return 0;
  } catch (const std::exception& e) {
    if (participant) participant->abort(e.what());
    std::cerr << "poro_solver (" << name << "): error: " << e.what() << "\n";
    return dynamic_cast<const InputError*>(&e) ? 2 : 1;
  }
}

}  // namespace asperity::poro
