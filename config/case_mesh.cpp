#include "config/case_mesh.hpp"

#include <filesystem>

#include "fem/gmsh_reader.hpp"
#include "fem/structured_mesh.hpp"

namespace asperity::cfg {

Mesh<2> mesh_from_case(const CaseFile& c, const YAML::Node& node) {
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

}  // namespace asperity::cfg
