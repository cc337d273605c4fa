#pragma once
// Structured quadrilateral meshes: a logical nx x ny grid mapped bilinearly onto any convex
// quadrilateral (a rectangle is the common case), optionally graded. Boundaries are named
// bottom, right, top, left (in logical orientation), and outline (all four); the corners are
// node sets bottom_left,
// bottom_right, top_right, top_left.
#include <array>

#include "fem/mesh.hpp"

namespace asperity {

struct StructuredQuadSpec {
  // Corners counter-clockwise: bottom-left, bottom-right, top-right, top-left.
  std::array<Eigen::Vector2d, 4> corners{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 1),
                                         Eigen::Vector2d(0, 1)};
  int nx = 1, ny = 1;
  // Ratio of the last to the first cell size along x and y (1 = uniform).
  double grading_x = 1, grading_y = 1;
  std::string subdomain = "domain";
};

StructuredQuadSpec rectangle(const Eigen::Vector2d& origin, const Eigen::Vector2d& size, int nx, int ny);
Mesh<2> make_structured_quad_mesh(const StructuredQuadSpec& spec);

// Logical coordinates in [0, 1] of n cells whose sizes grow geometrically by `grading` overall.
std::vector<double> graded_points(int n, double grading);

}  // namespace asperity
