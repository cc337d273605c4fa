#pragma once
// Gauss-Legendre rules on [-1, 1]^dim as tensor products of the 1D rule.
#include <Eigen/Dense>
#include <vector>

namespace asperity {

template <int dim>
struct QuadratureRule {
  std::vector<Eigen::Matrix<double, dim, 1>> points;
  std::vector<double> weights;
  int size() const { return int(weights.size()); }
};

// n points per direction (1 <= n <= 6): exact for polynomials of degree 2n - 1 per direction.
QuadratureRule<1> gauss_1d(int n);

template <int dim>
QuadratureRule<dim> gauss(int n);

// The n-point rule on [-1, 1] as plain lists, computed once per n (hot loops over points).
struct GaussPoints {
  std::vector<double> x, w;
};
const GaussPoints& gauss_points(int n);

}  // namespace asperity
