#include "config/monitor_spec.hpp"

#include <algorithm>

#include "base/text.hpp"

namespace asperity::cfg {

std::vector<MonitorSpec> monitor_specs(const CaseFile& c, const std::vector<std::string>& bodies,
                                       bool unknown_is_error) {
  std::vector<MonitorSpec> out;
  for (const YAML::Node& m : c.root()["monitors"]) {
    MonitorSpec s;
    s.name = m["name"].as<std::string>();
    s.type = m["type"].as<std::string>();
    s.quantity = m["quantity"].as<std::string>();
    s.component = m["component"].as<std::string>();
    s.scale = c.number(m["scale"]);
    s.body = m["body"].as<std::string>();
    s.node = m;
    auto it = std::find(bodies.begin(), bodies.end(), s.body);
    if (it == bodies.end()) {
      if (!unknown_is_error) continue;
      c.fail(
          m["body"],
          "monitor '" + s.name + "' names body '" + s.body + "', which does not exist" + did_you_mean(s.body, bodies),
          "bodies: " + join(bodies));
    }
    s.body_index = int(it - bodies.begin());
    out.push_back(std::move(s));
  }
  return out;
}

double component_of(const Eigen::Vector2d& v, const std::string& component) {
  return component == "x" ? v.x() : component == "y" ? v.y() : v.norm();
}

}  // namespace asperity::cfg
