#include "solid_solver/coupled_body.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "config/case_schema.hpp"
#include "coupling_lib/case_config.hpp"
#include "coupling_lib/participant.hpp"
#include "fem/log.hpp"
#include "fem/text.hpp"
#include "solid_solver/monitors.hpp"
#include "solid_solver/solid_case.hpp"

namespace asperity::solid {
namespace {

// This body's side of a case interface: its boundary name.
std::string my_side(const cfg::CaseFile& c, const std::string& interface, const std::string& body) {
  for (const YAML::Node& in : c.root()["interfaces"]) {
    if (in["name"].as<std::string>() != interface) continue;
    for (const auto& side : in["between"]) {
      std::string s = side.as<std::string>();
      if (s.substr(0, s.find('.')) == body) return s.substr(s.find('.') + 1);
    }
    throw UserError("body '" + body + "' is not a side of interface '" + interface + "'");
  }
  throw UserError("no interface named '" + interface + "'");
}

struct Binding {
  std::string data, mesh, boundary, quantity;
  bool read;
  std::vector<int> to_mesh;  // boundary node j -> mesh node (identity for own meshes)
};

}  // namespace

int run_coupled_body(const std::string& case_path, const std::vector<std::string>& overrides,
                     const std::string& name, const std::string& report) {
  Logger log("solid:" + name);
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<coupling::Participant> participant;
  try {
    cfg::CaseFile c = cfg::CaseFile::load(case_path, overrides, cfg::case_schema());
    const coupling::CouplingConfig config = coupling::coupling_config_from_case(c);
    YAML::Node body;
    std::vector<std::string> bodies;
    for (const YAML::Node& b : c.root()["bodies"]) {
      bodies.push_back(b["name"].as<std::string>());
      if (bodies.back() == name && b["type"].as<std::string>() == "solid") body.reset(b);
    }
    if (!body) throw UserError("no solid body named '" + name + "'" + did_you_mean(name, bodies));
    SolidSetup setup = solid_setup_from_case(c, body);
    // Which data this body exchanges, on which of its boundaries.
    std::vector<Binding> bindings;
    for (const auto& d : config.data) {
      bool reads = std::count(d.readers.begin(), d.readers.end(), name) > 0;
      if (!reads && d.writer != name) continue;
      const auto& mc = config.mesh_config(d.mesh);
      if (mc.interface.empty())
        throw UserError("coupling mesh '" + d.mesh + "' names no interface: a body participant needs "
                        "'interface:' to know which of its boundaries it is");
      Binding b{d.name, d.mesh, my_side(c, mc.interface, name), d.meaning(), reads, {}};
      if (reads && b.quantity == "displacement") setup.coupled_dirichlet.push_back(b.boundary);
      bindings.push_back(b);
    }
    setup.name = name;
    SolidField field(std::move(setup));
    participant = std::make_unique<coupling::Participant>(name, config);
    coupling::Participant& p = *participant;
    for (const auto& mc : config.meshes) {
      if (mc.owner != name) continue;
      InterfaceMesh im = field.interface_mesh(my_side(c, mc.interface, name));
      std::vector<double> xy;
      for (int n : im.nodes) xy.insert(xy.end(), {field.mesh().nodes[size_t(n)].x(), field.mesh().nodes[size_t(n)].y()});
      p.set_mesh(mc.name, xy, im.segments);
    }
    p.initialize();
    // Nodes of received meshes must coincide with ours (matching interfaces).
    for (auto& b : bindings) {
      const auto& mesh = p.mesh(b.mesh);
      auto nodes = field.mesh().boundary_nodes(b.boundary);
      if (mesh.n_nodes() != int(nodes.size()))
        throw UserError("interface mesh '" + b.mesh + "' has " + std::to_string(mesh.n_nodes()) +
                        " nodes, boundary '" + b.boundary + "' of '" + name + "' has " +
                        std::to_string(nodes.size()) + ": non-matching interfaces need a mapping, "
                        "which does not exist yet");
      for (size_t j = 0; j < nodes.size(); ++j) {
        const auto& X = field.mesh().nodes[size_t(nodes[j])];
        int match = -1;
        for (int k = 0; k < mesh.n_nodes(); ++k)
          if (std::hypot(mesh.coords[size_t(2 * k)] - X.x(), mesh.coords[size_t(2 * k + 1)] - X.y()) < 1e-9 * (1 + X.norm()))
            match = k;
        if (match < 0)
          throw UserError("node (" + std::to_string(X.x()) + ", " + std::to_string(X.y()) + ") of '" + name +
                          "' has no counterpart on interface mesh '" + b.mesh + "' (non-matching meshes)");
        b.to_mesh.push_back(match);
      }
    }
    std::vector<Monitor> monitors = read_monitors(c, {&field}, true);
    std::unique_ptr<XdmfWriter> out;
    if (const char* run = std::getenv("ASPERITY_RUN_DIR")) {
      std::string dir = std::string(run) + "/results";
      std::filesystem::create_directories(dir);
      out = std::make_unique<XdmfWriter>(dir + "/" + name + ".h5", dir + "/" + name + ".xdmf", field.mesh(), name);
    }
    field.initialize(0);
    if (out) out->write_step(0, field.output_fields());
    const double step = c.root()["time"]["step"].as<double>();
    SolidField::Checkpoint saved = field.checkpoint();
    int newton = 0;
    while (p.is_coupling_ongoing()) {
      if (p.requires_writing_checkpoint()) saved = field.checkpoint();
      const double dt = std::min(step, p.max_time_step_size());
      for (const auto& b : bindings) {
        if (!b.read) continue;
        std::vector<double> mesh_values(size_t(2 * b.to_mesh.size())), mine(mesh_values.size());
        p.read_data(b.mesh, b.data, mesh_values);
        for (size_t j = 0; j < b.to_mesh.size(); ++j)
          for (int i = 0; i < 2; ++i) mine[2 * j + size_t(i)] = mesh_values[size_t(2 * b.to_mesh[j] + i)];
        if (b.quantity == "displacement") field.set_interface_displacements(b.boundary, mine);
        else if (b.quantity == "force") field.set_interface_forces(b.boundary, mine);
        else throw UserError("solid_solver cannot read '" + b.quantity + "' (data '" + b.data + "')");
      }
      NewtonReport rep = field.solve_step(p.time() + dt);
      newton += rep.iterations;
      if (!rep.converged)
        throw SolverError("body '" + name + "': Newton did not converge at t = " + std::to_string(p.time() + dt) +
                          ": " + rep.failure + "\n" + rep.history());
      for (const auto& b : bindings) {
        if (b.read) continue;
        std::vector<double> mine;
        if (b.quantity == "displacement") mine = field.interface_displacements(b.boundary);
        else if (b.quantity == "position") mine = field.interface_positions(b.boundary);
        else if (b.quantity == "velocity") mine = field.interface_velocities(b.boundary);
        else if (b.quantity == "force") {
          // The force this body exerts on its neighbour: minus what its supports exert on it.
          mine = field.interface_reactions(b.boundary);
          for (double& f : mine) f = -f;
        } else {
          throw UserError("solid_solver cannot write '" + b.quantity + "' (data '" + b.data + "')");
        }
        std::vector<double> mesh_values(mine.size());
        for (size_t j = 0; j < b.to_mesh.size(); ++j)
          for (int i = 0; i < 2; ++i) mesh_values[size_t(2 * b.to_mesh[j] + i)] = mine[2 * j + size_t(i)];
        p.write_data(b.mesh, b.data, mesh_values);
      }
      p.advance(dt);
      if (p.requires_reading_checkpoint()) {
        field.restore(saved);
      } else {
        field.accept_step();
        if (p.is_time_window_complete()) {
          for (Monitor& m : monitors) {
            m.series.t.push_back(field.time());
            m.series.v.push_back(monitor_value(m, field));
          }
          if (out) out->write_step(field.time(), field.output_fields());
        }
      }
    }
    p.finalize();
    std::map<std::string, double> metrics;
    for (const Monitor& m : monitors) metrics[m.name] = series_final(m.series);
    const auto& r = p.report();
    nlohmann::json j = {{"participant", name}, {"windows", r.windows}, {"iterations", r.iterations},
                        {"iterations_total", r.iterations_total}, {"iterations_max", r.iterations_max},
                        {"coupling_s", r.coupling_s}, {"solver_s", r.solver_s},
                        {"wall_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()}};
    j["extra"] = {{"dofs", field.n_free_dofs()}, {"newton_iterations", newton}};
    for (const auto& [k, v] : metrics) j["extra"][k] = v;
    if (!report.empty()) std::ofstream(report) << j.dump(2) << "\n";
    return 0;
  } catch (const std::exception& e) {
    if (participant) participant->abort(e.what());
    std::cerr << "solid_solver (" << name << "): error: " << e.what() << "\n";
    return dynamic_cast<const InputError*>(&e) ? 2 : 1;
  }
}

}  // namespace asperity::solid
