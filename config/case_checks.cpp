#include "config/case_checks.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "base/text.hpp"
#include "config/case_mesh.hpp"
#include "config/case_schema.hpp"
#include "config/contact_monitors.hpp"
#include "config/metrics.hpp"
#include "config/resources.hpp"
#include "config/time_grid.hpp"

namespace asperity::cfg {

void require_boundary(const CaseFile& c, const Mesh<2>& mesh, const YAML::Node& node, bool allow_node_set) {
  std::string name = node.as<std::string>();
  if (mesh.has_boundary(name) || (allow_node_set && mesh.node_sets.count(name))) return;
  std::vector<std::string> names;
  for (const auto& [k, v] : mesh.boundaries) names.push_back(k);
  if (allow_node_set)
    for (const auto& [k, v] : mesh.node_sets) names.push_back(k);
  c.fail(node, "the mesh has no boundary named '" + name + "'" + did_you_mean(name, names),
         "boundaries of this mesh: " + join(names));
}

YAML::Node require_curve(const CaseFile& c, const YAML::Node& holder) {
  std::string name = holder["curve"].as<std::string>();
  YAML::Node curves = c.root()["curves"];
  if (!curves[name]) {
    std::vector<std::string> names;
    for (auto it : curves) names.push_back(it.first.as<std::string>());
    c.fail(holder["curve"], "no time curve named '" + name + "'" + did_you_mean(name, names),
           names.empty() ? "define it under 'curves:'" : "curves defined: " + join(names));
  }
  return curves[name];
}

YAML::Node require_body(const CaseFile& c, const YAML::Node& node, const std::string& what) {
  std::string name = node.as<std::string>();
  std::vector<std::string> names;
  for (const YAML::Node& b : c.root()["bodies"]) {
    names.push_back(b["name"].as<std::string>());
    if (names.back() == name) return b;
  }
  c.fail(node, what + " names body '" + name + "', which does not exist" + did_you_mean(name, names),
         names.empty() ? "the case has no bodies" : "bodies: " + join(names));
}

std::string body_type(const CaseFile& c, const std::string& name) {
  for (const YAML::Node& b : c.root()["bodies"])
    if (b["name"].as<std::string>() == name) return b["type"].as<std::string>();
  return "";
}

namespace {

// An fsi or fpi interface: [fluid.NAME, body.boundary] with the body a solid (fsi) or a poro
// layer (fpi), and a boundary that lies in the fluid's box (else the fluid never meets it).
void check_wetted_interface(const CaseFile& c, const YAML::Node& in, const std::map<std::string, Mesh<2>>& meshes) {
  const std::string type = in["type"].as<std::string>();
  if (type != "fsi" && type != "fpi") return;
  const std::string name = in["name"].as<std::string>();
  const std::string fluid_side = in["between"][0].as<std::string>(), other = in["between"][1].as<std::string>();
  const std::string fluid = fluid_side.substr(0, fluid_side.find('.')), body = other.substr(0, other.find('.'));
  if (body_type(c, fluid) != "fluid")
    c.fail(in["between"][0], "interface '" + name + "' (" + type + ") must name the fluid first: [fluid.NAME, " +
                                 (type == "fsi" ? "solid" : "layer") + ".boundary]; '" + fluid + "' is a " +
                                 body_type(c, fluid) + " body");
  const std::string want = type == "fsi" ? "solid" : "poro";
  if (body_type(c, body) != want)
    c.fail(in["between"][1], "interface '" + name + "' is of type " + type + ", which couples the fluid with a " +
                                 (type == "fsi" ? "solid" : "poro layer") + "; '" + body + "' is a " +
                                 body_type(c, body) + " body",
           type == "fsi" ? "a poro layer's boundary wetted by the fluid is an fpi interface"
                         : "a solid's boundary wetted by the fluid is an fsi interface");
  if (!meshes.count(body)) return;
  const Mesh<2>& mesh = meshes.at(body);
  const std::string boundary = other.substr(other.find('.') + 1);
  if (!mesh.has_boundary(boundary)) return;  // reported above
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (int n : mesh.boundary_nodes(boundary)) lo = lo.cwiseMin(mesh.nodes[size_t(n)]), hi = hi.cwiseMax(mesh.nodes[size_t(n)]);
  for (const YAML::Node& b : c.root()["bodies"]) {
    if (b["name"].as<std::string>() != fluid) continue;
    const Eigen::Vector2d o(c.number(b["grid"]["origin"][0]), c.number(b["grid"]["origin"][1]));
    const Eigen::Vector2d sz(c.number(b["grid"]["size"][0]), c.number(b["grid"]["size"][1]));
    const double tol = 1e-9 * sz.norm();
    if ((hi.array() < o.array() - tol).any() || (lo.array() > (o + sz).array() + tol).any())
      c.fail(in["between"][1],
             "interface '" + name + "': boundary '" + boundary + "' of '" + body + "' (spanning [" +
                 std::to_string(lo.x()) + ", " + std::to_string(hi.x()) + "] x [" + std::to_string(lo.y()) + ", " +
                 std::to_string(hi.y()) + "]) lies outside the fluid's grid (" + std::to_string(o.x()) + " ... " +
                 std::to_string(o.x() + sz.x()) + " x " + std::to_string(o.y()) + " ... " +
                 std::to_string(o.y() + sz.y()) + "): the fluid never meets it",
             "move the grid over the body, or name the boundary the fluid wets");
  }
}

// In a static or steady run a solid (or a layer's skeleton) needs displacement conditions that
// hold it in x and in y; without them its first Newton step solves a singular system (a residual
// of 5e11 and a hint about the time step). Held means: a displacement condition with those
// components, or a coupling that gives it displacements (a tie) or springs (robin_stiffness).
// Rotations are not judged here.
void check_rigid_motion(const CaseFile& c, const YAML::Node& body) {
  const YAML::Node& root = c.root();
  const std::string name = body["name"].as<std::string>();
  const std::string mode = root["time"]["mode"].as<std::string>();
  if (mode == "dynamic") return;  // inertia holds it
  bool x = false, y = false;
  for (const YAML::Node& bc : body["boundary_conditions"]) {
    if (bc["type"].as<std::string>() != "displacement") continue;
    const std::string comp = bc["components"] ? bc["components"].as<std::string>() : "all";
    x = x || comp == "all" || comp == "x" || comp == "normal";
    y = y || comp == "all" || comp == "y" || comp == "normal";
  }
  if (root["coupling"])
    for (const YAML::Node& d : root["coupling"]["data"]) {
      bool reads = false;
      for (const YAML::Node& r : d["to"]) reads = reads || r.as<std::string>() == name;
      const std::string q = d["quantity"] ? d["quantity"].as<std::string>() : "";
      if (reads && q == "displacement" && d["from"].as<std::string>() != name) x = y = true;
    }
  for (const YAML::Node& in : root["interfaces"])
    if (in["robin_stiffness"])
      for (const YAML::Node& side : in["between"])
        if (side.as<std::string>().substr(0, side.as<std::string>().find('.')) == name) x = y = true;
  if (x && y) return;
  const std::string what = !x && !y ? "in x nor in y" : !x ? "in x" : "in y";
  c.fail(body["name"],
         "body '" + name + "': no displacement condition holds it " + what + ": a " + mode +
             " run then solves a singular system (a rigid motion)",
         "add one, e.g. {boundary: bottom, type: displacement, value: [0, 0]}, or run it dynamic (time.mode: dynamic "
         "and a density)");
}

void check_body(const CaseFile& c, const YAML::Node& body, std::map<std::string, Mesh<2>>& meshes) {
  const std::string name = body["name"].as<std::string>();
  if (body["type"].as<std::string>() == "fluid") {
    // The fluid's geometry (box, grid, embedded bodies) is checked by fluid_solver itself.
    for (const YAML::Node& bc : body["boundary_conditions"])
      if (bc["curve"]) require_curve(c, bc);
    return;
  }
  // A dynamic run needs the body's mass (the solvers refuse it as well; validate says so first).
  if (c.root()["time"]["mode"].as<std::string>() == "dynamic" && body["material"] &&
      !(body["material"]["density"] && c.number(body["material"]["density"]) > 0))
    c.fail(body["material"],
           std::string(body["type"].as<std::string>() == "poro" ? "layer '" : "body '") + name +
               "': a dynamic run needs material.density > 0",
           "set material.density, or time.mode: static");
  Mesh<2> mesh = mesh_from_case(c, body["mesh"]);
  if (body["type"].as<std::string>() == "solid") {
    for (const YAML::Node& bc : body["boundary_conditions"]) {
      require_boundary(c, mesh, bc["boundary"], bc["type"].as<std::string>() == "displacement");
      if (bc["curve"]) require_curve(c, bc);
    }
    if (body["body_force"] && body["body_force"]["curve"]) require_curve(c, body["body_force"]);
  }
  meshes.emplace(name, std::move(mesh));
}

}  // namespace

namespace {

// Robin ties (docs/coupling.md): the force of a tie with robin_stiffness is read by solids only
// (they have the springs); a body that reads back what it writes does so only for a solid's
// displacement on such a tie (the springs' anchor).
void check_robin_ties(const CaseFile& c) {
  const YAML::Node& root = c.root();
  if (!root["coupling"]) return;
  auto interface_of_mesh = [&](const std::string& mesh) {
    for (const YAML::Node& m : root["coupling"]["meshes"])
      if (m["name"].as<std::string>() == mesh && m["interface"]) {
        for (const YAML::Node& i : root["interfaces"])
          if (i["name"].as<std::string>() == m["interface"].as<std::string>()) return i;
      }
    return YAML::Node();
  };
  for (const YAML::Node& d : root["coupling"]["data"]) {
    const YAML::Node tie = interface_of_mesh(d["mesh"].as<std::string>());
    const bool robin = tie && tie["robin_stiffness"];
    const std::string writer = d["from"].as<std::string>(), quantity = d["quantity"] ? d["quantity"].as<std::string>() : "";
    for (const YAML::Node& to : d["to"]) {
      const std::string reader = to.as<std::string>();
      if (robin && quantity == "force" && reader != writer && body_type(c, reader) != "solid")
        c.fail(tie["robin_stiffness"],
               "interface '" + tie["name"].as<std::string>() + "' has robin_stiffness, but its force '" +
                   d["name"].as<std::string>() + "' is read by '" + reader + "', a " + body_type(c, reader) +
                   " body: only a solid has Robin springs",
               "let the solid side read the force (and write the displacement), or remove robin_stiffness");
      // (a participant that is not a body, the contact broker, iterates its own unknowns so)
      if (reader == writer && !body_type(c, writer).empty() &&
          !(robin && quantity == "displacement" && body_type(c, writer) == "solid"))
        c.fail(to,
               "data '" + d["name"].as<std::string>() + "' lists its writer '" + writer +
                   "' among its readers: reading back its own data is only meant for a solid's displacement "
                   "on a tie with robin_stiffness (the springs' anchor, docs/coupling.md)",
               "remove '" + writer + "' from 'to', or give the interface robin_stiffness");
    }
  }
}

// A monitor point must lie in its body's extent (the reference configuration): outside, the
// value would come from the nearest node and look valid.
void check_monitor_point(const CaseFile& c, const YAML::Node& monitor, const YAML::Node& point, const YAML::Node& body,
                         const std::map<std::string, Mesh<2>>& meshes) {
  if (!point.IsSequence() || point.size() != 2) return;
  const std::string name = body["name"].as<std::string>();
  double x0, x1, y0, y1;
  if (body["type"].as<std::string>() == "fluid") {
    const YAML::Node g = body["grid"];
    if (!g["origin"] || !g["size"]) return;  // a graded grid: its extent is checked where it is built
    x0 = c.number(g["origin"][0]), y0 = c.number(g["origin"][1]);
    x1 = x0 + c.number(g["size"][0]), y1 = y0 + c.number(g["size"][1]);
  } else {
    auto it = meshes.find(name);
    if (it == meshes.end() || it->second.nodes.empty()) return;
    const MeshBounds b = mesh_bounds(it->second);
    x0 = b.x0, x1 = b.x1, y0 = b.y0, y1 = b.y1;
  }
  const double x = c.number(point[0]), y = c.number(point[1]);
  const double tol = 1e-9 * std::max({x1 - x0, y1 - y0, 1e-300});
  if (x >= x0 - tol && x <= x1 + tol && y >= y0 - tol && y <= y1 + tol) return;
  std::ostringstream where;
  where << "[" << x << ", " << y << "] lies outside body '" << name << "', whose extent is [" << x0 << ", " << x1
        << "] x [" << y0 << ", " << y1 << "]";
  c.fail(point, "monitor '" + monitor["name"].as<std::string>() + "': the point " + where.str(),
         "monitor points are in the body's reference configuration; move the point into the body");
}

void check_scene_without_variants(const CaseFile& c) {
  const YAML::Node root = c.root();
  check_resources(c);  // before any mesh is built: a huge one would take the memory first
  // A run of more steps than anyone waits for (time.end = 1e308) is a typo, refused before the
  // step list takes the memory.
  constexpr long kMaxSteps = 10000000;
  if (root["time"] && time_step_count(time_grid_spec(root["time"]), kMaxSteps) > kMaxSteps) {
    char what[160];
    std::snprintf(what, sizeof what, "the run would take more than %ld time steps (end %g, step %g)", kMaxSteps,
                  root["time"]["end"].as<double>(), root["time"]["step"].as<double>());
    c.fail(root["time"]["end"], what, "check time.end and time.step (or let the steps grow: time.step_growth)");
  }
  std::map<std::string, Mesh<2>> meshes;
  std::set<std::string> body_names;
  for (const YAML::Node& b : root["bodies"]) {
    if (!body_names.insert(b["name"].as<std::string>()).second)
      c.fail(b["name"], "two bodies are named '" + b["name"].as<std::string>() + "'", "body names must be unique");
    check_body(c, b, meshes);
  }
  std::set<std::string> monitor_names;
  for (const YAML::Node& m : root["monitors"]) {
    YAML::Node body = require_body(c, m["body"], "monitor '" + m["name"].as<std::string>() + "'");
    if (!monitor_names.insert(m["name"].as<std::string>()).second)
      c.fail(m["name"], "two monitors are named '" + m["name"].as<std::string>() + "'");
    std::string type = m["type"].as<std::string>();
    if (type == "point" && !m["point"]) c.fail(m, "a point monitor needs 'point: [x, y]'");
    for (const char* key : {"point", "to"})
      if (m[key]) check_monitor_point(c, m, m[key], body, meshes);
    if (type == "reaction") {
      if (!m["boundary"]) c.fail(m, "a reaction monitor needs 'boundary'");
      require_boundary(c, meshes.at(body["name"].as<std::string>()), m["boundary"], false);
    }
  }
  std::set<std::string> metric_names(monitor_names);
  for (const YAML::Node& in : root["interfaces"])  // the broker's own monitors
    if (in["type"].as<std::string>() == "contact")
      for (const std::string& k : contact_monitor_names()) metric_names.insert(in["name"].as<std::string>() + "_" + k);
  for (const YAML::Node& d : root["metrics"]) {
    std::string of = d["of"].as<std::string>();
    const std::string dtype = d["type"].as<std::string>();
    if (dtype == "spread" || dtype == "median_spread" || dtype == "max_of" || dtype == "expression") {
      // a pattern or an expression over metrics: checked when the metrics exist
      metric_names.insert(d["name"].as<std::string>());
      continue;
    }
    if (dtype == "max_abs_expression") {  // an expression of the monitors, curves and t
      std::vector<std::string> monitors(monitor_names.begin(), monitor_names.end());
      for (const YAML::Node& in : root["interfaces"])
        if (in["type"].as<std::string>() == "contact")
          for (const std::string& k : contact_monitor_names()) monitors.push_back(in["name"].as<std::string>() + "_" + k);
      c.expression(d["of"], expression_metric_variables(c, monitors));
      metric_names.insert(d["name"].as<std::string>());
      continue;
    }
    const bool a_curve = dtype == "at_times" && root["curves"] && root["curves"][of];
    if (dtype == "at_times" && !d["times"]) c.fail(d, "an at_times metric needs 'times: [t1, t2, ...]'");
    if (dtype == "first_time" && bool(d["below"]) == bool(d["above"]))
      c.fail(d, "a first_time metric needs one of 'below: LEVEL' or 'above: LEVEL'");
    if (!metric_names.count(of) && !a_curve) {
      std::vector<std::string> names(metric_names.begin(), metric_names.end());
      c.fail(d["of"], "metric '" + d["name"].as<std::string>() + "' is computed from '" + of +
                          "', which is neither a monitor nor an earlier metric" + did_you_mean(of, names));
    }
    if (d["type"].as<std::string>() == "relative_error" && !d["reference"])
      c.fail(d, "a relative_error metric needs 'reference'");
    metric_names.insert(d["name"].as<std::string>());
  }
  std::set<std::string> interface_names;
  for (const YAML::Node& i : root["interfaces"]) {
    if (!interface_names.insert(i["name"].as<std::string>()).second)
      c.fail(i["name"], "two interfaces are named '" + i["name"].as<std::string>() + "'");
    for (const YAML::Node& side : i["between"]) {
      std::string s = side.as<std::string>();
      auto dot = s.find('.');
      if (dot == std::string::npos || dot == 0 || dot + 1 == s.size())
        c.fail(side, "interface side '" + s + "' must be body.boundary", "e.g. stamp.bottom");
      std::vector<std::string> names(body_names.begin(), body_names.end());
      if (!body_names.count(s.substr(0, dot)))
        c.fail(side,
               "interface '" + i["name"].as<std::string>() + "' names body '" + s.substr(0, dot) +
                   "', which does not exist" + did_you_mean(s.substr(0, dot), names),
               "bodies: " + join(names));
      if (!meshes.count(s.substr(0, dot))) continue;  // a fluid side names the embedded body it creates
      const Mesh<2>& mesh = meshes.at(s.substr(0, dot));
      if (!mesh.has_boundary(s.substr(dot + 1)))
        c.fail(side,
               "body '" + s.substr(0, dot) + "' has no boundary '" + s.substr(dot + 1) + "'" +
                   did_you_mean(s.substr(dot + 1),
                                [&] {
                                  std::vector<std::string> b;
                                  for (const auto& [k, v] : mesh.boundaries) b.push_back(k);
                                  return b;
                                }()),
               "its boundaries: " + mesh.boundary_names());
    }
  }
  for (const YAML::Node& i : root["interfaces"]) check_wetted_interface(c, i, meshes);
  check_robin_ties(c);
  if (root["participants"].size() > 0) {
    std::vector<std::string> coupled;
    if (root["coupling"])
      for (const auto& p : root["coupling"]["participants"]) coupled.push_back(p.as<std::string>());
    for (auto it : root["participants"]) {
      std::string name = it.first.as<std::string>();
      if (std::find(coupled.begin(), coupled.end(), name) == coupled.end())
        c.fail(it.first, "participants." + name + " is not a participant of the coupling" + did_you_mean(name, coupled),
               coupled.empty() ? "a case without 'coupling:' runs its solver directly"
                               : "coupling participants: " + join(coupled));
    }
  }
  // Last: a coupling error (a missing Robin tie, ...) is the more specific message.
  for (const YAML::Node& b : root["bodies"])
    if (b["type"].as<std::string>() != "fluid") check_rigid_motion(c, b);
}

}  // namespace

void check_scene(const CaseFile& c, const std::vector<std::string>& overrides) {
  check_scene_without_variants(c);
  // Each variant of the study must be a valid case too.
  for (const YAML::Node& v : c.root()["study"]["variants"]) {
    std::vector<std::string> o = overrides;
    for (auto it : v["set"]) {
      YAML::Emitter e;
      e << YAML::Flow << it.second;
      o.push_back(it.first.as<std::string>() + "=" + e.c_str());
    }
    try {
      check_scene_without_variants(CaseFile::load(c.path(), o, case_schema()));
    } catch (const UserError& e) {
      c.fail(v["name"], "study variant '" + v["name"].as<std::string>() + "' is not a valid case: " + e.what());
    }
  }
}

}  // namespace asperity::cfg
