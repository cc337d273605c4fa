#include "config/contact_gap.hpp"

#include <algorithm>

#include "config/case_mesh.hpp"

namespace asperity::cfg {

double mean_boundary_segment(const CaseFile& c, const std::string& body, const std::string& boundary) {
  for (const YAML::Node& b : c.root()["bodies"]) {
    if (b["name"].as<std::string>() != body) continue;
    const Mesh<2> mesh = mesh_from_case(c, b["mesh"]);
    double length = 0;
    const auto& facets = mesh.boundary(boundary);
    for (const auto& f : facets) {
      const auto fn = mesh.facet_nodes(f);
      length += (mesh.nodes[size_t(fn[1])] - mesh.nodes[size_t(fn[0])]).norm();
    }
    return facets.empty() ? 0.0 : length / double(facets.size());
  }
  return 0;
}

double contact_closing_gap(const CaseFile& c, const YAML::Node& interface) {
  if (interface["closing_gap"]) return interface["closing_gap"].as<double>();
  const std::string side = interface["between"][0].as<std::string>();
  return 2e-2 * mean_boundary_segment(c, side.substr(0, side.find('.')), side.substr(side.find('.') + 1));
}

double contact_c_n(const CaseFile& c, const YAML::Node& interface) {
  if (interface["c_n"]) return interface["c_n"].as<double>();
  std::string body[2], boundary;
  for (int s = 0; s < 2; ++s) {
    const std::string side = interface["between"][s].as<std::string>();
    body[s] = side.substr(0, side.find('.'));
    if (s == 0) boundary = side.substr(side.find('.') + 1);
  }
  double E = 1e300;
  for (const YAML::Node& b : c.root()["bodies"]) {
    const std::string name = b["name"].as<std::string>();
    if ((name == body[0] || name == body[1]) && b["material"]["E"]) E = std::min(E, b["material"]["E"].as<double>());
  }
  return E / mean_boundary_segment(c, body[0], boundary);
}

}  // namespace asperity::cfg
