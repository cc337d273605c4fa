#include "solid_solver/monitors.hpp"

#include "base/text.hpp"

namespace asperity::solid {

std::vector<Monitor> read_monitors(const cfg::CaseFile& c, const std::vector<const SolidField*>& fields,
                                   bool skip_others) {
  std::vector<std::string> names;
  for (const auto& f : fields) names.push_back(f->setup().name);
  std::vector<Monitor> out;
  for (cfg::MonitorSpec& s : cfg::monitor_specs(c, names, !skip_others)) {
    Monitor mon{std::move(s)};
    const YAML::Node& m = mon.spec.node;
    const std::string& type = mon.spec.type;
    if (type == "leak_rate" || (type == "point" && mon.spec.quantity != "displacement" &&
                                mon.spec.quantity != "velocity" && mon.spec.quantity != "position"))
      c.fail(m,
             "monitor '" + mon.spec.name + "': body '" + mon.spec.body + "' is a solid; " +
                 (type == "leak_rate" ? std::string("leak rates") : "quantity '" + mon.spec.quantity + "'") +
                 " exist only for poro layers",
             "solids monitor displacement, velocity or position");
    const Mesh<2>& mesh = fields[size_t(mon.spec.body_index)]->mesh();
    if (type == "point") {
      if (!m["point"]) c.fail(m, "a point monitor needs 'point: [x, y]'");
      mon.node = mesh.nearest_node({m["point"][0].as<double>(), m["point"][1].as<double>()});
    } else if (type == "reaction") {
      if (!m["boundary"]) c.fail(m, "a reaction monitor needs 'boundary'");
      mon.boundary = m["boundary"].as<std::string>();
      if (!mesh.has_boundary(mon.boundary))
        c.fail(m["boundary"], "body '" + mon.spec.body + "' has no boundary '" + mon.boundary + "'",
               "boundaries: " + mesh.boundary_names());
    }
    out.push_back(std::move(mon));
  }
  return out;
}

double monitor_value(const Monitor& m, const SolidField& f) {
  const double scale = m.spec.scale;
  if (m.spec.type == "energy") return scale * (f.kinetic_energy() + f.strain_energy());
  if (m.spec.type == "momentum") return scale * cfg::component_of(f.momentum(), m.spec.component);
  if (m.spec.type == "reaction") return scale * cfg::component_of(f.reaction(m.boundary), m.spec.component);
  Eigen::Vector2d v = m.spec.quantity == "velocity" ? f.nodal_velocity(m.node) : f.nodal_displacement(m.node);
  if (m.spec.quantity == "position") v += f.mesh().nodes[size_t(m.node)];
  return scale * cfg::component_of(v, m.spec.component);
}

std::vector<std::string> monitor_names(const std::vector<Monitor>& monitors) {
  std::vector<std::string> names;
  for (const Monitor& m : monitors) names.push_back(m.spec.name);
  return names;
}

}  // namespace asperity::solid
