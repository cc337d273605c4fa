#pragma once
// Nodal 2-vectors of a boundary as coupling data: gathered from a field's per-node storage, and
// the prescribed values of a coupled Dirichlet boundary checked and stored.
#include <map>
#include <span>
#include <string>
#include <vector>

#include "fem/mesh.hpp"

namespace asperity {

// v[stride * n + offset + i], i = 0, 1, for the boundary's nodes in Mesh::boundary_nodes order.
std::vector<double> boundary_vectors(const Mesh<2>& m, const std::string& boundary, std::span<const double> v,
                                     int stride, int offset = 0);

// Stores `values` as the coupled displacements of `boundary` in `coupled` (one entry per coupled
// Dirichlet boundary, sized at set-up); `who` ("body 'flag'") names the field in the errors.
void set_coupled_values(std::map<std::string, std::vector<double>>& coupled, const std::string& who,
                        const std::string& boundary, std::span<const double> values);

}  // namespace asperity
