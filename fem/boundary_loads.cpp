#include "fem/boundary_loads.hpp"

#include <cmath>

namespace asperity {

void add_traction_loads(const Mesh<2>& m, const std::vector<LoadCondition>& loads, double t, double weight, int stride,
                        std::vector<double>& f) {
  const double gp = 1.0 / std::sqrt(3.0);
  for (const LoadCondition& load : loads) {
    const auto& facets = m.boundary(load.boundary);
    double scale = load.curve(t) * weight;
    if (load.total_force) {
      double length = 0;
      for (const auto& fc : facets) {
        auto fn = m.facet_nodes(fc);
        length += (m.nodes[size_t(fn[1])] - m.nodes[size_t(fn[0])]).norm();
      }
      scale /= length;
    }
    for (const auto& fc : facets) {
      auto fn = m.facet_nodes(fc);
      const Eigen::Vector2d &A = m.nodes[size_t(fn[0])], &B = m.nodes[size_t(fn[1])];
      const double half = 0.5 * (B - A).norm();
      for (double xi : {-gp, gp}) {
        const Eigen::Vector2d X = 0.5 * (1 - xi) * A + 0.5 * (1 + xi) * B;
        const Eigen::Vector2d tr(load.value[0]({X.x(), X.y(), t}), load.value[1]({X.x(), X.y(), t}));
        const double Na[2] = {0.5 * (1 - xi), 0.5 * (1 + xi)};
        for (int a = 0; a < 2; ++a)
          for (int i = 0; i < 2; ++i) f[size_t(stride * fn[a] + i)] += scale * Na[a] * tr[i] * half;
      }
    }
  }
}

void add_nodal_forces(const Mesh<2>& m, const std::string& boundary, std::span<const double> forces, double weight,
                      int stride, int offset, std::vector<double>& f) {
  const std::vector<int> nodes = m.boundary_nodes(boundary);
  for (size_t j = 0; j < nodes.size(); ++j)
    for (int i = 0; i < 2; ++i) f[size_t(stride * nodes[j] + offset + i)] += weight * forces[2 * j + size_t(i)];
}

}  // namespace asperity
