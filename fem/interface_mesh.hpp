#pragma once
// The interface mesh of a named boundary: its nodes (sorted mesh node ids) and its segments as
// pairs of indices into them, oriented with the body on the left.
#include <array>
#include <string>
#include <vector>

#include "fem/mesh.hpp"

namespace asperity {

struct InterfaceMesh {
  std::vector<int> nodes;                    // mesh node ids
  std::vector<std::array<int, 2>> segments;  // indices into nodes; the body lies to the left
};

InterfaceMesh interface_mesh(const Mesh<2>& mesh, const std::string& boundary);

}  // namespace asperity
