#pragma once
// Unstructured mesh of tensor-product cells (Q1 quadrilaterals in 2D, hexahedra in 3D) with named
// boundaries (sets of cell faces), named subdomains (cell tags) and named node sets.
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <map>
#include <string>
#include <vector>

namespace asperity {

// Reference cell [-1,1]^dim; vertices counter-clockwise in 2D (Gmsh/VTK/XDMF order).
template <int dim>
struct ReferenceCell;

template <>
struct ReferenceCell<2> {
  static constexpr int n_vertices = 4;
  static constexpr int n_faces = 4;
  static constexpr int n_face_vertices = 2;
  static constexpr double vertex[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  // Face f joins vertices f and f+1; walking them keeps the cell on the left.
  static constexpr int face_vertex[4][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
};

template <int dim>
class Mesh {
 public:
  using Point = Eigen::Matrix<double, dim, 1>;
  static constexpr int nv = ReferenceCell<dim>::n_vertices;
  static constexpr int nfv = ReferenceCell<dim>::n_face_vertices;
  using Cell = std::array<int, nv>;

  struct Facet {
    int cell;
    int face;  // local face number in the reference cell
  };

  std::vector<Point> nodes;
  std::vector<Cell> cells;
  std::vector<int> cell_subdomain;  // index into subdomain_names
  std::vector<std::string> subdomain_names;
  std::map<std::string, std::vector<Facet>> boundaries;
  std::map<std::string, std::vector<int>> node_sets;  // named single points (corners, probes)

  int n_nodes() const { return int(nodes.size()); }
  int n_cells() const { return int(cells.size()); }
  std::array<int, nfv> facet_nodes(const Facet& f) const;
  bool has_boundary(const std::string& name) const { return boundaries.count(name) > 0; }
  // Sorted unique nodes of a named boundary; throws a UserError listing the known names.
  std::vector<int> boundary_nodes(const std::string& name) const;
  const std::vector<Facet>& boundary(const std::string& name) const;
  std::string boundary_names() const;  // "a, b, c" for messages
  int nearest_node(const Point& p) const;
  // Outward unit normals at the nodes of a boundary, averaged over adjacent facets by length.
  std::vector<Point> boundary_node_normals(const std::string& name, const std::vector<int>& nodes_of_boundary) const;
  // Reorders clockwise cells and rejects degenerate ones; returns how many were flipped. Must run
  // before boundary facets are built (they refer to local faces).
  int orient_cells();
};

// The axis-aligned box around a 2D mesh's nodes.
struct MeshBounds {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
};
inline MeshBounds mesh_bounds(const Mesh<2>& m) {
  MeshBounds b;
  for (const auto& p : m.nodes) {
    b.x0 = std::min(b.x0, p.x()), b.x1 = std::max(b.x1, p.x());
    b.y0 = std::min(b.y0, p.y()), b.y1 = std::max(b.y1, p.y());
  }
  return b;
}

// Dimension-specific members (only 2D exists so far).
template <>
std::vector<Mesh<2>::Point> Mesh<2>::boundary_node_normals(const std::string&, const std::vector<int>&) const;
template <>
int Mesh<2>::orient_cells();
extern template class Mesh<2>;

}  // namespace asperity
