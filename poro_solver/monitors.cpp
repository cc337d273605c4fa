#include "poro_solver/monitors.hpp"

#include <algorithm>

#include "base/text.hpp"

namespace asperity::poro {

std::vector<Monitor> read_monitors(const cfg::CaseFile& c, const std::vector<const PoroField*>& fields) {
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
    if (it == names.end()) continue;  // another solver's body
    mon.body = int(it - names.begin());
    const PoroField& f = *fields[size_t(mon.body)];
    if (mon.type == "energy")
      c.fail(m["type"], "monitor '" + mon.name + "': energy monitors exist only for solids",
             "poro layers monitor point, reaction or leak_rate");
    if (mon.type == "point") {
      if (!m["point"]) c.fail(m, "a point monitor needs 'point: [x, y]'");
      mon.node = f.mesh().nearest_node({m["point"][0].as<double>(), m["point"][1].as<double>()});
    } else if (mon.type == "reaction") {
      if (!m["boundary"]) c.fail(m, "a reaction monitor needs 'boundary'");
      mon.boundary = m["boundary"].as<std::string>();
      if (!f.mesh().has_boundary(mon.boundary))
        c.fail(m["boundary"], "layer '" + body + "' has no boundary '" + mon.boundary + "'",
               "boundaries: " + f.mesh().boundary_names());
    } else if (mon.type == "leak_rate") {
      if (!m["section"]) c.fail(m, "a leak_rate monitor needs 'section'");
      mon.section = m["section"].as<std::string>();
      std::vector<std::string> sections;
      for (const Section& s : f.setup().sections) sections.push_back(s.name);
      if (std::find(sections.begin(), sections.end(), mon.section) == sections.end())
        c.fail(m["section"], "layer '" + body + "' has no section '" + mon.section + "'" +
                                 did_you_mean(mon.section, sections),
               sections.empty() ? "define it under the layer's 'sections:'" : "sections: " + join(sections));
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

double monitor_value(const Monitor& m, const PoroField& f) {
  if (m.type == "leak_rate") return m.scale * f.leak_rate(m.section);
  if (m.type == "reaction") return m.scale * pick(f.reaction(m.boundary), m.component);
  const int n = m.node;
  const std::string& q = m.quantity;
  if (q == "pressure") return m.scale * f.nodal_pressure(n);
  if (q == "porosity") return m.scale * f.projected().porosity[size_t(n)];
  Eigen::Vector2d v;
  if (q == "seepage") {
    auto pr = f.projected();
    v = {pr.seepage[size_t(2 * n)], pr.seepage[size_t(2 * n + 1)]};
  } else if (q == "fluid_velocity") {
    v = f.nodal_fluid_velocity(n);
  } else if (q == "velocity") {
    v = f.nodal_skeleton_velocity(n);
  } else {
    v = f.nodal_displacement(n);
    if (q == "position") v += f.mesh().nodes[size_t(n)];
  }
  return m.scale * pick(v, m.component);
}

}  // namespace asperity::poro
