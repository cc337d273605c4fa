#include "fem/interface_mesh.hpp"

#include <algorithm>

namespace asperity {

InterfaceMesh interface_mesh(const Mesh<2>& m, const std::string& boundary) {
  InterfaceMesh im;
  im.nodes = m.boundary_nodes(boundary);
  for (const auto& f : m.boundary(boundary)) {
    auto fn = m.facet_nodes(f);
    std::array<int, 2> seg;
    for (int k = 0; k < 2; ++k)
      seg[size_t(k)] = int(std::lower_bound(im.nodes.begin(), im.nodes.end(), fn[size_t(k)]) - im.nodes.begin());
    im.segments.push_back(seg);
  }
  return im;
}

}  // namespace asperity
