#include "poro_solver/monitors.hpp"

#include <algorithm>

#include "base/text.hpp"

namespace asperity::poro {

std::vector<Monitor> read_monitors(const cfg::CaseFile& c, const std::vector<const PoroField*>& fields) {
  std::vector<std::string> names;
  for (const auto& f : fields) names.push_back(f->setup().name);
  std::vector<Monitor> out;
  for (cfg::MonitorSpec& s : cfg::monitor_specs(c, names)) {
    Monitor mon{std::move(s)};
    const YAML::Node& m = mon.spec.node;
    const std::string& body = mon.spec.body;
    const PoroField& f = *fields[size_t(mon.spec.body_index)];
    if (mon.spec.type == "energy" || mon.spec.type == "momentum")
      c.fail(m["type"], "monitor '" + mon.spec.name + "': energy monitors exist only for solids",
             "poro layers monitor point, reaction or leak_rate");
    if (mon.spec.type == "point") {
      if (!m["point"]) c.fail(m, "a point monitor needs 'point: [x, y]'");
      mon.node = f.mesh().nearest_node({m["point"][0].as<double>(), m["point"][1].as<double>()});
    } else if (mon.spec.type == "reaction") {
      if (!m["boundary"]) c.fail(m, "a reaction monitor needs 'boundary'");
      mon.boundary = m["boundary"].as<std::string>();
      if (!f.mesh().has_boundary(mon.boundary))
        c.fail(m["boundary"], "layer '" + body + "' has no boundary '" + mon.boundary + "'",
               "boundaries: " + f.mesh().boundary_names());
    } else if (mon.spec.type == "leak_rate") {
      if (!m["section"]) c.fail(m, "a leak_rate monitor needs 'section'");
      mon.section = m["section"].as<std::string>();
      std::vector<std::string> sections;
      for (const Section& sec : f.setup().sections) sections.push_back(sec.name);
      if (std::find(sections.begin(), sections.end(), mon.section) == sections.end())
        c.fail(m["section"],
               "layer '" + body + "' has no section '" + mon.section + "'" + did_you_mean(mon.section, sections),
               sections.empty() ? "define it under the layer's 'sections:'" : "sections: " + join(sections));
    }
    out.push_back(std::move(mon));
  }
  return out;
}

double monitor_value(const Monitor& m, const PoroField& f) {
  const double scale = m.spec.scale;
  const std::string& component = m.spec.component;
  if (m.spec.type == "leak_rate") return scale * f.leak_rate(m.section);
  if (m.spec.type == "reaction") return scale * cfg::component_of(f.reaction(m.boundary), component);
  const int n = m.node;
  const std::string& q = m.spec.quantity;
  if (q == "pressure") return scale * f.nodal_pressure(n);
  if (q == "porosity") return scale * f.projected().porosity[size_t(n)];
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
  return scale * cfg::component_of(v, component);
}

std::vector<std::string> monitor_names(const std::vector<Monitor>& monitors) {
  std::vector<std::string> names;
  for (const Monitor& m : monitors) names.push_back(m.spec.name);
  return names;
}

}  // namespace asperity::poro
