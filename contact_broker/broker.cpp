#include "contact_broker/broker.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>

#include "config/case_mesh.hpp"
#include "config/case_schema.hpp"
#include "config/metrics.hpp"
#include "config/run_dir.hpp"
#include "contact_broker/mortar.hpp"
#include "coupling_lib/binding/case_config.hpp"
#include "coupling_lib/core/participant.hpp"
#include "base/log.hpp"
#include "base/run_context.hpp"
#include "coupling_lib/binding/progress_observer.hpp"

namespace asperity::contact {
namespace {

struct Side {
  std::string body, boundary;
  std::string mesh, position, force;  // coupling names
};

struct Pair {
  std::string name;
  Side slave, master;
  std::string lambda;  // data of the multipliers (on the slave mesh)
  std::string active_flags;  // optional: 1 on active slave nodes (a poro layer's no-outflow terms)
  double c_n = 0, search = 0.1;
  std::vector<char> active;
  int changes_total = 0;
};

Side side_of(const std::string& s) { return {s.substr(0, s.find('.')), s.substr(s.find('.') + 1), "", "", ""}; }

Surface surface(const coupling::MeshView& m, const std::vector<double>& x) {
  Surface s;
  for (int i = 0; i < m.n_nodes(); ++i) s.x.emplace_back(x[size_t(2 * i)], x[size_t(2 * i + 1)]);
  for (const auto& seg : m.segments) s.segments.push_back(seg);
  return s;
}

}  // namespace

int run_broker(const std::string& case_path, const std::vector<std::string>& overrides,
               const std::string& name, const std::string& report) {
  Logger log("contact");
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<coupling::Participant> participant;
  try {
    cfg::CaseFile c = cfg::CaseFile::load(case_path, overrides, cfg::case_schema());
    const coupling::CouplingConfig config = coupling::coupling_config_from_case(c);
    std::vector<Pair> pairs;
    for (const YAML::Node& in : c.root()["interfaces"]) {
      if (in["type"].as<std::string>() != "contact") continue;
      Pair p;
      p.name = in["name"].as<std::string>();
      p.slave = side_of(in["between"][0].as<std::string>());
      p.master = side_of(in["between"][1].as<std::string>());
      p.search = in["search_distance"].as<double>();
      // Coupling names: the meshes on this interface, owned by the bodies; data by quantity.
      for (const auto& m : config.meshes) {
        if (m.interface != p.name) continue;
        Side* s = m.owner == p.slave.body ? &p.slave : m.owner == p.master.body ? &p.master : nullptr;
        if (!s) throw UserError("coupling mesh '" + m.name + "' of interface '" + p.name + "' is owned by '" + m.owner +
                                "', which is neither side of it");
        s->mesh = m.name;
      }
      for (const Side* s : {&p.slave, &p.master})
        if (s->mesh.empty())
          throw UserError("interface '" + p.name + "': no coupling mesh of body '" + s->body +
                          "' (add meshes: [{name: ..., owner: " + s->body + ", interface: " + p.name + "}])");
      for (const auto& d : config.data) {
        for (Side* s : {&p.slave, &p.master}) {
          if (d.mesh != s->mesh) continue;
          if (d.writer == s->body && d.meaning() == "position") s->position = d.name;
          if (d.writer == name && d.meaning() == "force") s->force = d.name;
        }
        if (d.mesh == p.slave.mesh && d.writer == name && d.meaning() == "multiplier") p.lambda = d.name;
        if (d.mesh == p.slave.mesh && d.writer == name && d.meaning() == "active") p.active_flags = d.name;
      }
      for (const Side* s : {&p.slave, &p.master})
        if (s->position.empty() || s->force.empty())
          throw UserError("interface '" + p.name + "': body '" + s->body + "' needs a 'position' data set from it "
                          "and a 'force' data set from '" + name + "' on mesh '" + s->mesh + "'");
      if (p.lambda.empty())
        throw UserError("interface '" + p.name + "': the broker needs a 'multiplier' data set on mesh '" +
                        p.slave.mesh + "' written and read by '" + name + "'");
      // c_n: given, or E / h of the softer body.
      if (in["c_n"]) {
        p.c_n = in["c_n"].as<double>();
      } else {
        double E = 1e300;
        for (const YAML::Node& b : c.root()["bodies"]) {
          std::string bn = b["name"].as<std::string>();
          if ((bn == p.slave.body || bn == p.master.body) && b["material"]["E"]) E = std::min(E, b["material"]["E"].as<double>());
        }
        Mesh<2> mesh;
        for (const YAML::Node& b : c.root()["bodies"])
          if (b["name"].as<std::string>() == p.slave.body) mesh = cfg::mesh_from_case(c, b["mesh"]);
        double len = 0;
        const auto& facets = mesh.boundary(p.slave.boundary);
        for (const auto& f : facets) {
          auto fn = mesh.facet_nodes(f);
          len += (mesh.nodes[size_t(fn[1])] - mesh.nodes[size_t(fn[0])]).norm();
        }
        p.c_n = E / (len / double(facets.size()));
      }
      pairs.push_back(p);
    }
    if (pairs.empty()) throw UserError("the case has no contact interface: no broker is needed");
    participant = std::make_unique<coupling::Participant>(name, config);
    coupling::report_progress(*participant);
    coupling::Participant& part = *participant;
    part.initialize();
    // The surfaces as received (reference configuration): sane, and not already inside each other.
    for (const Pair& p : pairs) {
      for (const Side* s : {&p.slave, &p.master}) {
        const auto& m = part.mesh(s->mesh);
        Surface surf = surface(m, m.coords);
        auto x = self_intersection(surf);
        if (x[0] >= 0)
          throw UserError("interface '" + p.name + "': the surface of '" + s->body + "." + s->boundary +
                          "' crosses itself (segments " + std::to_string(x[0]) + " and " + std::to_string(x[1]) +
                          "): check the mesh and the boundary's definition");
      }
      const auto& ms = part.mesh(p.slave.mesh);
      const auto& mm = part.mesh(p.master.mesh);
      MortarCoupling mc0 = mortar_coupling(surface(ms, ms.coords), surface(mm, mm.coords), p.search);
      double worst = 0;
      int at = -1;
      for (size_t j = 0; j < mc0.gap.size(); ++j)
        if (mc0.D[j] > 0 && mc0.gap[j] / mc0.D[j] < worst) worst = mc0.gap[j] / mc0.D[j], at = int(j);
      double size = 0;
      for (const auto& seg : surface(ms, ms.coords).segments)
        size = std::max(size, std::hypot(ms.coords[size_t(2 * seg[1])] - ms.coords[size_t(2 * seg[0])],
                                         ms.coords[size_t(2 * seg[1] + 1)] - ms.coords[size_t(2 * seg[0] + 1)]));
      if (at >= 0 && worst < -1e-6 * size)
        throw UserError("interface '" + p.name + "': '" + p.slave.body + "' and '" + p.master.body +
                        "' interpenetrate at the start by up to " + std::to_string(-worst) + " near (" +
                        std::to_string(ms.coords[size_t(2 * at)]) + ", " + std::to_string(ms.coords[size_t(2 * at + 1)]) +
                        "): move the bodies apart (or let them touch) in the initial configuration");
    }
    int changes_in_window = 0, last_change = 0;
    std::vector<int> last_change_per_window;  // iteration (1-based) of the window's last change
    std::map<std::string, std::string> state_now, last_state;  // per pair: the multipliers as CSV
    std::vector<int> changes_per_window;  // active-set changes summed over each window's iterations
    std::map<std::string, TimeSeries> series;
    while (part.is_coupling_ongoing()) {
      const double dt = part.max_time_step_size();
      bool changed = false;
      int changes_now = 0;
      for (Pair& p : pairs) {
        const auto& ms = part.mesh(p.slave.mesh);
        const auto& mm = part.mesh(p.master.mesh);
        std::vector<double> xs(size_t(2 * ms.n_nodes())), xm(size_t(2 * mm.n_nodes())), lambda(size_t(ms.n_nodes()));
        part.read_data(p.slave.mesh, p.slave.position, xs);
        part.read_data(p.master.mesh, p.master.position, xm);
        part.read_data(p.slave.mesh, p.lambda, lambda);
        MortarCoupling mc = mortar_coupling(surface(ms, xs), surface(mm, xm), p.search);
        std::vector<double> fn(lambda.size(), 0.0);  // fluid pressure offset: none without fluid
        std::vector<char> before = p.active;
        int ch = update_multipliers(mc, p.c_n, fn, lambda, p.active);
        if (RunContext::get().contact_trace)
          std::fprintf(stderr, "trace window %d iteration %d: %d active, %d changed\n", part.window() + 1,
                       part.iteration() + 1, int(std::count(p.active.begin(), p.active.end(), 1)), ch);
        if (before.size() != p.active.size()) ch = int(std::count(p.active.begin(), p.active.end(), 1));
        changes_now += ch;
        changed = changed || ch > 0;
        std::vector<double> fs, fm;
        contact_forces(mc, lambda, fs, fm, mm.n_nodes());
        part.write_data(p.slave.mesh, p.lambda, lambda);
        part.write_data(p.slave.mesh, p.slave.force, fs);
        part.write_data(p.master.mesh, p.master.force, fm);
        if (!p.active_flags.empty()) {
          std::vector<double> flags(p.active.size());
          for (size_t j = 0; j < flags.size(); ++j) flags[j] = p.active[j] ? 1.0 : 0.0;
          part.write_data(p.slave.mesh, p.active_flags, flags);
        }
        // Monitored: total normal force, peak multiplier, active nodes and their extent.
        double force = 0, peak = 0, xmin = 1e300, xmax = -1e300;
        int active = 0;
        for (size_t j = 0; j < lambda.size(); ++j) {
          force += mc.D[j] * lambda[j];
          peak = std::max(peak, lambda[j]);
          if (p.active[j]) ++active, xmin = std::min(xmin, xs[2 * j]), xmax = std::max(xmax, xs[2 * j]);
        }
        const double t = part.time() + dt;
        auto put = [&](const std::string& k, double v) {
          series[p.name + "_" + k].t.push_back(t);
          series[p.name + "_" + k].v.push_back(v);
        };
        put("force", force);
        put("peak_pressure", peak);
        put("active_nodes", active);
        put("active_width", active ? xmax - xmin : 0.0);
        // The multipliers as pressures, for the uniformity of a patch test.
        double lo = 1e300, hi = -1e300;
        for (size_t j = 0; j < lambda.size(); ++j)
          if (p.active[j]) lo = std::min(lo, lambda[j]), hi = std::max(hi, lambda[j]);
        put("pressure_spread", active ? (hi - lo) / std::max(1e-300, 0.5 * (hi + lo)) : 0.0);
        std::string& csv = state_now[p.name];
        csv = "x,y,lambda,active,weight\n";
        for (size_t j = 0; j < lambda.size(); ++j) {
          char row[160];
          std::snprintf(row, sizeof row, "%.12g,%.12g,%.12g,%d,%.12g\n", xs[2 * j], xs[2 * j + 1], lambda[j],
                        int(p.active[j]), mc.D[j]);
          csv += row;
        }
      }
      if (changed) part.mark_topology_changed();
      changes_in_window += changes_now;
      if (changes_now > 0) last_change = part.iteration() + 1;
      last_state = state_now;
      part.advance(dt);
      if (part.requires_reading_checkpoint()) {
        for (auto& [k, s] : series) s.t.pop_back(), s.v.pop_back();  // keep converged iterates only
      } else if (part.is_time_window_complete()) {
        changes_per_window.push_back(changes_in_window);
        last_change_per_window.push_back(last_change);
        changes_in_window = 0;
        last_change = 0;
      }
    }
    part.finalize();
    const auto& r = part.report();
    nlohmann::json j = {{"participant", name}, {"windows", r.windows}, {"iterations", r.iterations},
                        {"iterations_total", r.iterations_total}, {"iterations_max", r.iterations_max},
                        {"coupling_s", r.coupling_s}, {"solver_s", r.solver_s},
                        {"active_set_changes", changes_per_window},
                        {"active_set_last_change_iteration", last_change_per_window},
                        {"wall_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()}};
    j["extra"] = nlohmann::json::object();
    for (const auto& [k, s] : series) j["extra"][k] = series_final(s);
    const std::string run = RunContext::get().run_dir;
    if (!run.empty()) {
      std::vector<std::string> cols{"t"};
      for (const auto& [k, s] : series) cols.push_back(k);
      TimeSeriesWriter w(std::string(run) + "/contact_monitors.csv", cols);
      const TimeSeries& first = series.begin()->second;
      for (size_t i = 0; i < first.t.size(); ++i) {
        std::vector<double> row{first.t[i]};
        for (const auto& [k, s] : series) row.push_back(s.v[i]);
        w.row(row);
      }
    }
    if (!run.empty())
      for (const auto& [pair, csv] : last_state) std::ofstream(std::string(run) + "/contact_" + pair + ".csv") << csv;
    if (!report.empty()) std::ofstream(report) << j.dump(2) << "\n";
    return 0;
  } catch (const std::exception& e) {
    if (participant) participant->abort(e.what());
    std::cerr << "contact_broker (" << name << "): error: " << e.what() << "\n";
    return dynamic_cast<const InputError*>(&e) ? 2 : 1;
  }
}

}  // namespace asperity::contact
