#include "fluid_solver/monitors.hpp"

#include "base/text.hpp"

namespace asperity::fluid {

std::vector<FluidMonitor> read_monitors(const cfg::CaseFile& c, const FluidField& f) {
  std::vector<FluidMonitor> out;
  for (cfg::MonitorSpec& s : cfg::monitor_specs(c, {f.setup().name})) {
    FluidMonitor fm{std::move(s)};
    const YAML::Node& m = fm.spec.node;
    const std::string& type = fm.spec.type;
    if (type == "force") {
      if (!m["boundary"]) c.fail(m, "a force monitor names the embedded body in 'boundary'");
      const std::string b = m["boundary"].as<std::string>();
      std::vector<std::string> names;
      for (size_t k = 0; k < f.setup().bodies.size(); ++k) {
        names.push_back(f.setup().bodies[k].name);
        if (names.back() == b) fm.body = int(k);
      }
      if (fm.body < 0) c.fail(m["boundary"], "no embedded body '" + b + "'" + did_you_mean(b, names));
    } else if (type == "point" || type == "pressure_difference") {
      if (!m["point"]) c.fail(m, "a " + type + " monitor needs 'point'");
      fm.point = {c.number(m["point"][0]), c.number(m["point"][1])};
      if (type == "pressure_difference") {
        if (!m["to"]) c.fail(m, "a pressure_difference monitor needs 'to'");
        fm.to = {c.number(m["to"][0]), c.number(m["to"][1])};
      } else if (fm.spec.quantity != "pressure" && fm.spec.quantity != "velocity") {
        c.fail(m["quantity"], "a fluid point monitor takes quantity pressure or velocity");
      }
    } else {
      c.fail(m["type"], "monitor type '" + type + "' does not apply to the fluid",
             "use force, point or pressure_difference");
    }
    out.push_back(std::move(fm));
  }
  return out;
}

double monitor_value(const FluidMonitor& m, const FluidField& f) {
  const double scale = m.spec.scale;
  if (m.spec.type == "force") return scale * cfg::component_of(f.body_force(m.body), m.spec.component);
  if (m.spec.type == "pressure_difference") return scale * (f.pressure(m.point) - f.pressure(m.to));
  if (m.spec.quantity == "pressure") return scale * f.pressure(m.point);
  return scale * cfg::component_of(f.velocity(m.point), m.spec.component);
}

std::vector<std::string> monitor_names(const std::vector<FluidMonitor>& monitors) {
  std::vector<std::string> names;
  for (const FluidMonitor& m : monitors) names.push_back(m.spec.name);
  return names;
}

}  // namespace asperity::fluid
