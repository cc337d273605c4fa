#pragma once
// Reader for Gmsh's ASCII .msh format 4.1 with first-order quadrilaterals. Physical curves become
// named boundaries, physical surfaces named subdomains, physical points named node sets.
// Unnamed physical groups are called "physical_<tag>".
#include <string>

#include "fem/mesh.hpp"

namespace asperity {

Mesh<2> read_gmsh(const std::string& path);

}  // namespace asperity
