#include "fluid_solver/monitors.hpp"

#include "base/text.hpp"

namespace asperity::fluid {
namespace {

double component(const Vec2& v, const std::string& c) {
  return c == "x" ? v.x() : c == "y" ? v.y() : v.norm();
}

}  // namespace

std::vector<FluidMonitor> read_monitors(const cfg::CaseFile& c, const FluidField& f) {
  std::vector<FluidMonitor> out;
  for (const YAML::Node& m : c.root()["monitors"]) {
    if (m["body"].as<std::string>() != f.setup().name) continue;
    FluidMonitor fm;
    fm.name = m["name"].as<std::string>();
    fm.type = m["type"].as<std::string>();
    fm.component = m["component"].as<std::string>();
    fm.quantity = m["quantity"].as<std::string>();
    fm.scale = c.number(m["scale"]);
    if (fm.type == "force") {
      if (!m["boundary"]) c.fail(m, "a force monitor names the embedded body in 'boundary'");
      const std::string b = m["boundary"].as<std::string>();
      std::vector<std::string> names;
      for (size_t k = 0; k < f.setup().bodies.size(); ++k) {
        names.push_back(f.setup().bodies[k].name);
        if (names.back() == b) fm.body = int(k);
      }
      if (fm.body < 0) c.fail(m["boundary"], "no embedded body '" + b + "'" + did_you_mean(b, names));
    } else if (fm.type == "point" || fm.type == "pressure_difference") {
      if (!m["point"]) c.fail(m, "a " + fm.type + " monitor needs 'point'");
      fm.point = {c.number(m["point"][0]), c.number(m["point"][1])};
      if (fm.type == "pressure_difference") {
        if (!m["to"]) c.fail(m, "a pressure_difference monitor needs 'to'");
        fm.to = {c.number(m["to"][0]), c.number(m["to"][1])};
      } else if (fm.quantity != "pressure" && fm.quantity != "velocity") {
        c.fail(m["quantity"], "a fluid point monitor takes quantity pressure or velocity");
      }
    } else {
      c.fail(m["type"], "monitor type '" + fm.type + "' does not apply to the fluid",
             "use force, point or pressure_difference");
    }
    out.push_back(fm);
  }
  return out;
}

double monitor_value(const FluidMonitor& m, const FluidField& f) {
  if (m.type == "force") return m.scale * component(f.body_force(m.body), m.component);
  if (m.type == "pressure_difference") return m.scale * (f.pressure(m.point) - f.pressure(m.to));
  if (m.quantity == "pressure") return m.scale * f.pressure(m.point);
  return m.scale * component(f.velocity(m.point), m.component);
}


}  // namespace asperity::fluid
