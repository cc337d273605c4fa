#include "config/case_mesh.hpp"

#include <filesystem>

#include "fem/gmsh_reader.hpp"
#include "fem/structured_mesh.hpp"

namespace asperity::cfg {

namespace {

// The named parts of boundaries the case defines (mesh.boundaries): facets whose midpoint lies in
// a box, with a tolerance of 1e-9 of the mesh's extent for midpoints on the box's edges.
void add_named_parts(const CaseFile& c, const YAML::Node& node, Mesh<2>& m) {
  if (!node["boundaries"] || node["boundaries"].size() == 0) return;
  Eigen::Vector2d lo = m.nodes.front(), hi = lo;
  for (const auto& x : m.nodes) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  const double tol = 1e-9 * (hi - lo).norm();
  for (const YAML::Node& part : node["boundaries"]) {
    const std::string name = part["name"].as<std::string>();
    if (m.has_boundary(name))
      c.fail(part["name"], "the mesh already has a boundary '" + name + "'", "give the part another name");
    const Eigen::Vector2d a(c.number(part["from"][0]), c.number(part["from"][1]));
    const Eigen::Vector2d b(c.number(part["to"][0]), c.number(part["to"][1]));
    const Eigen::Vector2d bl = a.cwiseMin(b), tr = a.cwiseMax(b);
    std::vector<Mesh<2>::Facet> facets;
    for (const YAML::Node& of : part["of"]) {
      const std::string parent = of.as<std::string>();
      if (!m.has_boundary(parent))
        c.fail(of, "the mesh has no boundary '" + parent + "'", "its boundaries: " + m.boundary_names());
      for (const auto& f : m.boundary(parent)) {
        const auto n = m.facet_nodes(f);
        const Eigen::Vector2d mid = 0.5 * (m.nodes[size_t(n[0])] + m.nodes[size_t(n[1])]);
        if ((mid.array() >= bl.array() - tol).all() && (mid.array() <= tr.array() + tol).all()) facets.push_back(f);
      }
    }
    if (facets.empty())
      c.fail(part, "boundary part '" + name + "' holds no facet: no facet midpoint of its boundaries lies in the box",
             "check from/to against the mesh (it spans [" + std::to_string(lo.x()) + ", " + std::to_string(hi.x()) +
                 "] x [" + std::to_string(lo.y()) + ", " + std::to_string(hi.y()) + "])");
    m.boundaries[name] = std::move(facets);
  }
}

Mesh<2> base_mesh(const CaseFile& c, const YAML::Node& node);

}  // namespace

Mesh<2> mesh_from_case(const CaseFile& c, const YAML::Node& node) {
  Mesh<2> m = base_mesh(c, node);
  add_named_parts(c, node, m);
  return m;
}

namespace {

Mesh<2> base_mesh(const CaseFile& c, const YAML::Node& node) {
  if (node["file"]) {
    std::string path = c.resolve_path(node["file"].as<std::string>());
    if (!std::filesystem::exists(path))
      c.fail(node["file"], "mesh file '" + path + "' not found", "paths are relative to the folder of the case file");
    return read_gmsh(path);
  }
  if (!node["cells"]) c.fail(node, "a generated mesh needs 'cells: [nx, ny]'");
  StructuredQuadSpec spec;
  spec.nx = node["cells"][0].as<int>();
  spec.ny = node["cells"][1].as<int>();
  spec.grading_x = node["grading"][0].as<double>();
  spec.grading_y = node["grading"][1].as<double>();
  if (node["rectangle"]) {
    Eigen::Vector2d o(node["rectangle"]["origin"][0].as<double>(), node["rectangle"]["origin"][1].as<double>());
    Eigen::Vector2d s(node["rectangle"]["size"][0].as<double>(), node["rectangle"]["size"][1].as<double>());
    spec.corners = rectangle(o, s, spec.nx, spec.ny).corners;
  } else {
    for (int k = 0; k < 4; ++k)
      spec.corners[size_t(k)] =
          Eigen::Vector2d(node["quadrilateral"][k][0].as<double>(), node["quadrilateral"][k][1].as<double>());
  }
  try {
    return make_structured_quad_mesh(spec);
  } catch (const UserError& e) {
    c.fail(node, e.what());
  }
}

}  // namespace

}  // namespace asperity::cfg
