#include "fem/structured_mesh.hpp"

#include <cmath>

#include "fem/errors.hpp"

namespace asperity {

StructuredQuadSpec rectangle(const Eigen::Vector2d& origin, const Eigen::Vector2d& size, int nx, int ny) {
  StructuredQuadSpec s;
  s.corners = {origin, origin + Eigen::Vector2d(size.x(), 0), origin + size, origin + Eigen::Vector2d(0, size.y())};
  s.nx = nx;
  s.ny = ny;
  return s;
}

std::vector<double> graded_points(int n, double grading) {
  std::vector<double> s(size_t(n) + 1, 0.0);
  double r = n > 1 ? std::pow(grading, 1.0 / (n - 1)) : 1.0;
  double h = 1.0, total = 0;
  std::vector<double> sizes(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) sizes[size_t(i)] = h, total += h, h *= r;
  for (int i = 0; i < n; ++i) s[size_t(i) + 1] = s[size_t(i)] + sizes[size_t(i)] / total;
  s[size_t(n)] = 1.0;
  return s;
}

Mesh<2> make_structured_quad_mesh(const StructuredQuadSpec& spec) {
  if (spec.nx < 1 || spec.ny < 1)
    throw UserError("a structured mesh needs at least 1 cell per direction (got " + std::to_string(spec.nx) + " x " +
                    std::to_string(spec.ny) + ")");
  if (!(spec.grading_x > 0) || !(spec.grading_y > 0)) throw UserError("mesh grading must be positive");
  Mesh<2> m;
  const int nx = spec.nx, ny = spec.ny;
  auto sx = graded_points(nx, spec.grading_x), sy = graded_points(ny, spec.grading_y);
  const auto& c = spec.corners;
  m.nodes.reserve(size_t((nx + 1) * (ny + 1)));
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      double u = sx[size_t(i)], v = sy[size_t(j)];
      m.nodes.push_back((1 - u) * (1 - v) * c[0] + u * (1 - v) * c[1] + u * v * c[2] + (1 - u) * v * c[3]);
    }
  auto node = [&](int i, int j) { return j * (nx + 1) + i; };
  m.cells.reserve(size_t(nx * ny));
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) m.cells.push_back({node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)});
  if (m.orient_cells() != 0)
    throw UserError(
        "structured mesh corners must be given counter-clockwise "
        "(bottom-left, bottom-right, top-right, top-left)");
  m.cell_subdomain.assign(m.cells.size(), 0);
  m.subdomain_names = {spec.subdomain};
  auto cell = [&](int i, int j) { return j * nx + i; };
  auto& bottom = m.boundaries["bottom"];
  auto& top = m.boundaries["top"];
  for (int i = 0; i < nx; ++i) {
    bottom.push_back({cell(i, 0), 0});
    top.push_back({cell(i, ny - 1), 2});
  }
  auto& right = m.boundaries["right"];
  auto& left = m.boundaries["left"];
  for (int j = 0; j < ny; ++j) {
    right.push_back({cell(nx - 1, j), 1});
    left.push_back({cell(0, j), 3});
  }
  // The whole outline, counter-clockwise (a body immersed in a fluid is wetted all round).
  auto& outline = m.boundaries["outline"];
  outline = bottom;
  outline.insert(outline.end(), right.begin(), right.end());
  outline.insert(outline.end(), top.rbegin(), top.rend());
  outline.insert(outline.end(), left.rbegin(), left.rend());
  m.node_sets["bottom_left"] = {node(0, 0)};
  m.node_sets["bottom_right"] = {node(nx, 0)};
  m.node_sets["top_right"] = {node(nx, ny)};
  m.node_sets["top_left"] = {node(0, ny)};
  return m;
}

}  // namespace asperity
