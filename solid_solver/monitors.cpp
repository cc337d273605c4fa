#include "solid_solver/monitors.hpp"

#include <algorithm>
#include <cmath>

#include "base/text.hpp"

namespace asperity::solid {

std::vector<Monitor> read_monitors(const cfg::CaseFile& c, const std::vector<const SolidField*>& fields,
                                   bool skip_others) {
  std::vector<Monitor> out;
  std::vector<std::string> names;
  for (const auto& f : fields) names.push_back(f->setup().name);
  for (const YAML::Node& m : c.root()["monitors"]) {
    Monitor mon;
    mon.name = m["name"].as<std::string>();
    mon.type = m["type"].as<std::string>();
    mon.quantity = m["quantity"].as<std::string>();
    mon.component = m["component"].as<std::string>();
    mon.scale = c.number(m["scale"]);
    std::string body = m["body"].as<std::string>();
    auto it = std::find(names.begin(), names.end(), body);
    if (it == names.end() && skip_others) continue;
    if (it == names.end())
      c.fail(m["body"], "monitor '" + mon.name + "' names body '" + body + "', which does not exist" +
                            did_you_mean(body, names), "bodies: " + join(names));
    mon.body = int(it - names.begin());
    if (mon.type == "leak_rate" || (mon.type == "point" && mon.quantity != "displacement" &&
                                    mon.quantity != "velocity" && mon.quantity != "position"))
      c.fail(m, "monitor '" + mon.name + "': body '" + body + "' is a solid; " +
                    (mon.type == "leak_rate" ? std::string("leak rates") : "quantity '" + mon.quantity + "'") +
                    " exist only for poro layers",
             "solids monitor displacement, velocity or position");
    const Mesh<2>& mesh = fields[size_t(mon.body)]->mesh();
    if (mon.type == "point") {
      if (!m["point"]) c.fail(m, "a point monitor needs 'point: [x, y]'");
      Eigen::Vector2d p(m["point"][0].as<double>(), m["point"][1].as<double>());
      mon.node = mesh.nearest_node(p);
    } else if (mon.type == "reaction") {
      if (!m["boundary"]) c.fail(m, "a reaction monitor needs 'boundary'");
      mon.boundary = m["boundary"].as<std::string>();
      if (!mesh.has_boundary(mon.boundary))
        c.fail(m["boundary"], "body '" + body + "' has no boundary '" + mon.boundary + "'",
               "boundaries: " + mesh.boundary_names());
    }
    out.push_back(std::move(mon));
  }
  return out;
}

namespace {
double pick(const Eigen::Vector2d& v, const std::string& component) {
  return component == "x" ? v.x() : component == "y" ? v.y() : v.norm();
}

}  // namespace

double monitor_value(const Monitor& m, const SolidField& f) {
  if (m.type == "energy") return m.scale * (f.kinetic_energy() + f.strain_energy());
  if (m.type == "reaction") return m.scale * pick(f.reaction(m.boundary), m.component);
  Eigen::Vector2d v = m.quantity == "velocity" ? f.nodal_velocity(m.node) : f.nodal_displacement(m.node);
  if (m.quantity == "position") v += f.mesh().nodes[size_t(m.node)];
  return m.scale * pick(v, m.component);
}

void derive_metrics(const cfg::CaseFile& c, const std::vector<Monitor>& monitors,
                    std::map<std::string, double>& metrics) {
  std::vector<std::pair<std::string, const TimeSeries*>> series;
  for (const Monitor& m : monitors) series.emplace_back(m.name, &m.series);
  derive_case_metrics(c, series, metrics);
}

}  // namespace asperity::solid
