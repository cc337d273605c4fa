#include "fem/quadrature.hpp"

#include <cmath>

#include "fem/errors.hpp"

namespace asperity {

QuadratureRule<1> gauss_1d(int n) {
  if (n < 1 || n > 6) throw UserError("Gauss rule with " + std::to_string(n) + " points: use 1 to 6");
  // Newton iteration on the Legendre polynomial P_n from the Chebyshev guess; converges to
  // machine precision in a few steps for n <= 6.
  QuadratureRule<1> q;
  for (int i = 0; i < n; ++i) {
    double x = std::cos(M_PI * (i + 0.75) / (n + 0.5)), dp = 0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = x;
      for (int k = 2; k <= n; ++k) {
        double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1, p1 = p2;
      }
      if (n == 1) p0 = 1, p1 = x;
      dp = n * (x * p1 - p0) / (x * x - 1);
      double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    q.points.push_back(Eigen::Matrix<double, 1, 1>(x));
    q.weights.push_back(2 / ((1 - x * x) * dp * dp));
  }
  return q;
}

const GaussPoints& gauss_points(int n) {
  static const std::vector<GaussPoints> rules = [] {
    std::vector<GaussPoints> r(7);
    for (int k = 1; k <= 6; ++k) {
      const QuadratureRule<1> q = gauss_1d(k);
      for (int i = 0; i < k; ++i)
        r[size_t(k)].x.push_back(q.points[size_t(i)][0]), r[size_t(k)].w.push_back(q.weights[size_t(i)]);
    }
    return r;
  }();
  if (n < 1 || n > 6) throw UserError("Gauss rule with " + std::to_string(n) + " points: use 1 to 6");
  return rules[size_t(n)];
}

template <>
QuadratureRule<1> gauss<1>(int n) {
  return gauss_1d(n);
}

template <>
QuadratureRule<2> gauss<2>(int n) {
  QuadratureRule<1> g = gauss_1d(n);
  QuadratureRule<2> q;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      q.points.emplace_back(g.points[size_t(i)][0], g.points[size_t(j)][0]);
      q.weights.push_back(g.weights[size_t(i)] * g.weights[size_t(j)]);
    }
  return q;
}

}  // namespace asperity
