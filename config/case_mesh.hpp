#pragma once
// Builds a body's mesh from its `mesh:` block: a Gmsh file or a generated structured mesh.
#include <yaml-cpp/yaml.h>

#include "config/case_file.hpp"
#include "fem/mesh.hpp"

namespace asperity::cfg {

Mesh<2> mesh_from_case(const CaseFile& c, const YAML::Node& mesh_node);

}  // namespace asperity::cfg
