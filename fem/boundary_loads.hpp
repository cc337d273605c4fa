#pragma once
// Consistent nodal forces of boundary loads, for fields that store `stride` unknowns per node
// (a solid 2, a poro layer 5: the force goes to the first two, or at `offset`).
#include <span>
#include <string>
#include <vector>

#include "fem/conditions.hpp"
#include "fem/mesh.hpp"

namespace asperity {

// The nominal tractions of `loads` at time t (2-point Gauss on each facet, a total force spread
// over the boundary's reference length), times `weight`, added to f[stride * node + i].
void add_traction_loads(const Mesh<2>& m, const std::vector<LoadCondition>& loads, double t, double weight, int stride,
                        std::vector<double>& f);

// Nodal forces of a boundary, 2 per node in Mesh::boundary_nodes order, times `weight`, added to
// f[stride * node + offset + i].
void add_nodal_forces(const Mesh<2>& m, const std::string& boundary, std::span<const double> forces, double weight,
                      int stride, int offset, std::vector<double>& f);

}  // namespace asperity
