#include "fluid_solver/coupled_fluid.hpp"

#include <chrono>
#include <iostream>
#include <map>
#include <numeric>

#include "config/case_schema.hpp"
#include "coupling_lib/binding/body_loop.hpp"
#include "coupling_lib/binding/case_config.hpp"
#include "coupling_lib/core/participant.hpp"
#include "coupling_lib/binding/restart_files.hpp"
#include "base/log.hpp"
#include "base/text.hpp"
#include "fluid_solver/fluid_case.hpp"
#include "fluid_solver/monitors.hpp"
#include "coupling_lib/binding/progress_observer.hpp"

namespace asperity::fluid {
namespace {
using coupling::BodyBinding;

// The order of the interface-mesh nodes along the boundary: a closed loop, or an open chain
// (its closing segment then runs inside another body, e.g. a flag's end inside its cylinder).
std::vector<int> boundary_loop(const coupling::MeshView& m, const std::string& name) {
  const int n = m.n_nodes();
  std::vector<std::vector<int>> next(static_cast<size_t>(n));
  for (const auto& sg : m.segments) {
    next[size_t(sg[0])].push_back(sg[1]);
    next[size_t(sg[1])].push_back(sg[0]);
  }
  int start = 0;
  for (int i = 0; i < n; ++i) {
    if (next[size_t(i)].size() > 2 || next[size_t(i)].empty())
      throw UserError("interface mesh '" + name + "' is not a simple curve (node " + std::to_string(i) + " has " +
                      std::to_string(next[size_t(i)].size()) + " neighbours)");
    if (next[size_t(i)].size() == 1) start = i;
  }
  std::vector<int> loop{start};
  std::vector<char> seen(size_t(n), 0);
  seen[size_t(start)] = 1;
  while (true) {
    int cur = loop.back(), nxt = -1;
    for (int k : next[size_t(cur)])
      if (!seen[size_t(k)]) nxt = k;
    if (nxt < 0) break;
    seen[size_t(nxt)] = 1;
    loop.push_back(nxt);
  }
  if (int(loop.size()) != n)
    throw UserError("interface mesh '" + name + "' has " + std::to_string(n) + " nodes but one curve through only " +
                    std::to_string(loop.size()) + ": it must be one connected boundary");
  return loop;
}

}  // namespace

int run_coupled_fluid(const std::string& case_path, const std::vector<std::string>& overrides,
                      const std::string& name, const std::string& report) {
  Logger log("fluid:" + name);
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<coupling::Participant> participant;
  try {
    cfg::CaseFile c = cfg::CaseFile::load(case_path, overrides, cfg::case_schema());
    const coupling::CouplingConfig config = coupling::coupling_config_from_case(c);
    const YAML::Node body = coupling::case_body(c, name, "fluid", "fluid body");
    FluidSetup setup = fluid_setup_from_case(c, body);
    std::vector<BodyBinding> bindings = coupling::body_bindings(c, config, name);
    participant = std::make_unique<coupling::Participant>(name, config);
    coupling::report_progress(*participant);
    coupling::Participant& p = *participant;
    p.initialize();  // the fluid owns no coupling mesh: it receives the solids' boundaries
    // Driven bodies: reference vertices in boundary order from the solid's interface mesh.
    std::map<std::string, int> body_of;
    for (size_t b = 0; b < setup.bodies.size(); ++b) body_of[setup.bodies[b].name] = int(b);
    struct Driven {
      std::vector<int> loop;
      std::vector<Vec2> reference, displacement, velocity;
    };
    std::map<int, Driven> driven;
    for (BodyBinding& b : bindings) {
      auto it = body_of.find(b.boundary);
      if (it == body_of.end() || !setup.bodies[size_t(it->second)].driven)
        throw UserError("coupling data '" + b.data + "' lives on '" + b.boundary + "', which is not a wetted "
                        "solid boundary of the fluid (an fsi interface side fluid." + b.boundary + ")");
      const coupling::MeshView& m = p.mesh(b.mesh);
      b.to_mesh.resize(size_t(m.n_nodes()));
      std::iota(b.to_mesh.begin(), b.to_mesh.end(), 0);  // values in mesh order
      Driven& d = driven[it->second];
      if (d.loop.empty()) {
        d.loop = boundary_loop(m, b.mesh);
        for (int k : d.loop) d.reference.push_back({m.coords[size_t(2 * k)], m.coords[size_t(2 * k + 1)]});
        d.displacement.assign(d.loop.size(), Vec2::Zero());
        d.velocity.assign(d.loop.size(), Vec2::Zero());
      }
    }
    FluidField field(std::move(setup));
    field.retain_cells_within_step(true);
    field.set_motion_limit(2);
    auto drive = [&](int b) {
      Driven& d = driven[b];
      std::vector<Vec2> x(d.loop.size());
      for (size_t k = 0; k < x.size(); ++k) x[k] = d.reference[k] + d.displacement[k];
      field.drive_body(b, x, d.velocity);
    };
    for (const auto& [b, d] : driven) drive(b);
    field.initialize(config.start_time);
    coupling::RestartFiles restart(c, name);
    if (const std::optional<StateFile> state = restart.restart_state()) field.load_state(*state);
    std::unique_ptr<XdmfWriter> out = coupling::run_dir_writer(name, field.mesh());
    if (out) out->write_step(field.time(), field.output_fields());
    auto read = [&](const BodyBinding& b, const std::vector<double>& values) {
      const int bi = body_of.at(b.boundary);
      Driven& d = driven[bi];
      std::vector<Vec2>* target = b.quantity == "displacement" ? &d.displacement
                                  : b.quantity == "velocity"   ? &d.velocity
                                                               : nullptr;
      if (!target) throw UserError("fluid_solver cannot read '" + b.quantity + "' (data '" + b.data + "'); it reads "
                                   "displacement and velocity");
      for (size_t k = 0; k < d.loop.size(); ++k)
        (*target)[k] = {values[size_t(2 * d.loop[k])], values[size_t(2 * d.loop[k] + 1)]};
      drive(bi);
    };
    auto write = [&](const BodyBinding& b) {
      if (b.quantity != "force") throw UserError("fluid_solver cannot write '" + b.quantity + "' (data '" + b.data + "')");
      const int bi = body_of.at(b.boundary);
      const Driven& d = driven[bi];
      const std::vector<Vec2> F = field.body_nodal_forces(bi);
      std::vector<double> v(2 * d.loop.size(), 0.0);
      for (size_t k = 0; k < d.loop.size(); ++k) {
        v[size_t(2 * d.loop[k])] = F[k].x();
        v[size_t(2 * d.loop[k] + 1)] = F[k].y();
      }
      return v;
    };
    std::vector<FluidMonitor> monitors = read_monitors(c, field);
    std::vector<std::string> monitor_names;
    for (const FluidMonitor& m : monitors) monitor_names.push_back(m.name);
    coupling::MonitorLog mlog(name, monitor_names);
    auto values = [&] {
      std::vector<double> v;
      for (const FluidMonitor& m : monitors) v.push_back(monitor_value(m, field));
      return v;
    };
    // A change of the active cells inside a window makes the fluid's response jump: worth knowing
    // when the coupling iterations stall.
    int rebuilds = field.topology_rebuilds(), topology_changes = 0;
    auto on_iteration = [&](int w, int i) {
      mlog.iteration(w, i, p.time() + p.max_time_step_size(), values());
      const bool changed = field.topology_rebuilds() != rebuilds;
      if (changed) rebuilds = field.topology_rebuilds(), ++topology_changes;
      const cut::CutStatistics& cs = field.cut_mesh().statistics();
      log.debug("window " + std::to_string(w + 1) + ", iteration " + std::to_string(i + 1) + ": " +
                (changed ? "the active cells changed, " : "") + std::to_string(field.n_free_dofs()) +
                " unknowns, " + std::to_string(cs.cut) + " cut cells (smallest fraction " +
                std::to_string(cs.smallest_fraction) + "), " + std::to_string(cs.retained) + " retained, " +
                std::to_string(cs.ghost_faces) + " ghost faces");
    };
    auto on_window = [&] {
      mlog.window(field.time(), values());
      if (out) out->write_step(field.time(), field.output_fields());
      restart.window_done(field, !p.is_coupling_ongoing());
    };
    const double step = c.root()["time"]["step"].as<double>();
    const int newton = restart.keep_state_on_failure(field, [&] {
      return coupling::couple_body(p, field, bindings, step, "fluid '" + name + "'", read, write, on_window, on_iteration);
    });
    p.finalize();
    std::map<std::string, double> extra = {{"dofs", field.n_free_dofs()}, {"newton_iterations", newton},
                                           {"cut_cells", field.cut_mesh().statistics().cut},
                                           {"exposed_nodes", field.exposed_nodes()},
                                           {"topology_changes", topology_changes}};
    for (size_t b = 0; b < field.setup().bodies.size(); ++b) {  // final forces, rigid and driven bodies
      const Vec2 F = field.body_force(int(b));
      extra[field.setup().bodies[b].name + "_fx"] = F.x();
      extra[field.setup().bodies[b].name + "_fy"] = F.y();
    }
    coupling::write_body_report(report, p, name,
                                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), extra);
    return 0;
  } catch (const std::exception& e) {
    if (participant) participant->abort(e.what());
    std::cerr << "fluid_solver (" << name << "): error: " << e.what() << "\n";
    return dynamic_cast<const InputError*>(&e) ? 2 : 1;
  }
}

}  // namespace asperity::fluid
