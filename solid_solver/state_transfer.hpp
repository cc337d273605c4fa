#pragma once
// Moving a solid's state onto another mesh of the same body (a restart on a refined flag: grid
// sequencing, as the fluid does on its grid). Nodal fields are evaluated on the old mesh at the
// new nodes; boundary forces go over as traction per length (their sum is kept exactly when the
// new boundary nodes include the old ones, to the interpolation error otherwise).
#include <Eigen/Dense>

#include <array>
#include <span>
#include <vector>

namespace asperity::solid {

using Vec2 = Eigen::Vector2d;

struct QuadMesh {
  std::vector<Vec2> nodes;                // reference coordinates
  std::vector<std::array<int, 4>> cells;  // Q1 cells, counter-clockwise
};

// The Q1 field `values` (`comps` per node of `from`) at `points`: in the cell that contains the
// point, or, for a point outside the old mesh (a curved boundary meshed twice), in the nearest
// cell at the nearest point of it. Throws UserError for a point farther than `max_gap` from it.
std::vector<double> interpolate_nodal(const QuadMesh& from, std::span<const double> values, int comps,
                                      const std::vector<Vec2>& points, double max_gap);

struct BoundaryLoad {
  std::vector<Vec2> nodes;                 // boundary nodes (reference coordinates)
  std::vector<std::array<int, 2>> facets;  // segments, indices into nodes
  std::vector<Vec2> force;                 // nodal force per node
};

// The nodal forces `from` on the boundary discretised by `to_nodes` / `to_facets`: the traction
// per length at the old nodes (force over the node's half facets), evaluated at the new nodes
// by projection onto the nearest old segment, times the new nodes' half facets. Throws UserError
// for a new node farther than `max_gap` from every old segment.
std::vector<Vec2> transfer_boundary_forces(const BoundaryLoad& from, const std::vector<Vec2>& to_nodes,
                                           const std::vector<std::array<int, 2>>& to_facets, double max_gap);

}  // namespace asperity::solid
