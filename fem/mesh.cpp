#include "fem/mesh.hpp"

#include <algorithm>
#include <limits>

#include "fem/errors.hpp"

namespace asperity {

template <int dim>
std::array<int, Mesh<dim>::nfv> Mesh<dim>::facet_nodes(const Facet& f) const {
  std::array<int, nfv> out;
  for (int k = 0; k < nfv; ++k) out[k] = cells[size_t(f.cell)][size_t(ReferenceCell<dim>::face_vertex[f.face][k])];
  return out;
}

template <int dim>
std::string Mesh<dim>::boundary_names() const {
  std::string s;
  for (const auto& [name, facets] : boundaries) s += (s.empty() ? "" : ", ") + name;
  return s.empty() ? "(none)" : s;
}

template <int dim>
const std::vector<typename Mesh<dim>::Facet>& Mesh<dim>::boundary(const std::string& name) const {
  auto it = boundaries.find(name);
  if (it == boundaries.end())
    throw UserError("the mesh has no boundary named '" + name + "'; its boundaries are: " + boundary_names());
  return it->second;
}

template <int dim>
std::vector<int> Mesh<dim>::boundary_nodes(const std::string& name) const {
  std::vector<int> out;
  for (const Facet& f : boundary(name))
    for (int n : facet_nodes(f)) out.push_back(n);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

template <int dim>
int Mesh<dim>::nearest_node(const Point& p) const {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n_nodes(); ++i) {
    double d = (nodes[size_t(i)] - p).squaredNorm();
    if (d < best_d) best_d = d, best = i;
  }
  return best;
}

template <>
std::vector<Mesh<2>::Point> Mesh<2>::boundary_node_normals(const std::string& name,
                                                           const std::vector<int>& nodes_of_boundary) const {
  std::vector<Point> normals(nodes_of_boundary.size(), Point::Zero());
  for (const Facet& f : boundary(name)) {
    auto fn = facet_nodes(f);
    Point t = nodes[size_t(fn[1])] - nodes[size_t(fn[0])];
    Point n(t.y(), -t.x());  // outward for counter-clockwise cells; |n| = facet length
    for (int v : fn) {
      auto it = std::lower_bound(nodes_of_boundary.begin(), nodes_of_boundary.end(), v);
      normals[size_t(it - nodes_of_boundary.begin())] += n;
    }
  }
  for (Point& n : normals) n.normalize();
  return normals;
}

template <>
int Mesh<2>::orient_cells() {
  if (!boundaries.empty()) throw std::logic_error("orient_cells must run before boundary facets are built");
  int flipped = 0;
  for (size_t c = 0; c < cells.size(); ++c) {
    Cell& cell = cells[c];
    const Point &a = nodes[size_t(cell[0])], &b = nodes[size_t(cell[1])], &d = nodes[size_t(cell[2])],
                &e = nodes[size_t(cell[3])];
    // Twice the signed area of the quadrilateral (shoelace on its diagonals).
    Point d1 = d - a, d2 = e - b;
    double area2 = d1.x() * d2.y() - d1.y() * d2.x();
    if (std::abs(area2) < 1e-300) throw UserError("mesh cell " + std::to_string(c) + " is degenerate (zero area)");
    if (area2 < 0) {
      std::swap(cell[1], cell[3]);
      ++flipped;
    }
  }
  return flipped;
}

template class Mesh<2>;

}  // namespace asperity
