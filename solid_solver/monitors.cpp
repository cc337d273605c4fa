#include "solid_solver/monitors.hpp"

#include <algorithm>
#include <cmath>

#include "fem/text.hpp"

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
  for (const Monitor& m : monitors) metrics[m.name] = series_final(m.series);
  for (const YAML::Node& d : c.root()["metrics"]) {
    std::string name = d["name"].as<std::string>(), type = d["type"].as<std::string>();
    std::string of = d["of"].as<std::string>();
    const Monitor* mon = nullptr;
    std::vector<std::string> names;
    for (const Monitor& m : monitors) {
      names.push_back(m.name);
      if (m.name == of) mon = &m;
    }
    if (type == "relative_error") {
      if (!d["reference"]) c.fail(d, "a relative_error metric needs 'reference'");
      auto it = metrics.find(of);
      if (it == metrics.end())
        c.fail(d["of"], "metric '" + name + "' refers to '" + of + "', which is not a metric" +
                            did_you_mean(of, names));
      double ref = c.number(d["reference"]);
      metrics[name] = std::abs(it->second - ref) / std::abs(ref);
      continue;
    }
    if (!mon)
      c.fail(d["of"], "metric '" + name + "' refers to monitor '" + of + "', which does not exist" +
                          did_you_mean(of, names), "monitors: " + join(names));
    const TimeSeries& s = mon->series;
    metrics[name] = type == "final"       ? series_final(s)
                    : type == "max"       ? series_max(s)
                    : type == "min"       ? series_min(s)
                    : type == "amplitude" ? series_amplitude(s)
                    : type == "period"    ? series_period(s)
                                          : series_relative_drift(s);
  }
}

}  // namespace asperity::solid
