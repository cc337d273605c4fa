#include "config/contact_gap.hpp"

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

}  // namespace asperity::cfg
