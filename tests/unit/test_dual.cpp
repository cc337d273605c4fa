// Forward-mode AD against central differences, and the DofMap ties the rigid plates use.
#include <gtest/gtest.h>

#include <cmath>

#include "fem/dof_map.hpp"
#include "fem/dual.hpp"

using namespace asperity;

namespace {
template <class T>
T sample(const T& a, const T& b) {
  using std::exp, std::log, std::sqrt, std::sin;
  return a * b / (1.0 + a * a) - 3.0 / b + sqrt(a + 2.0) * log(b) + exp(-a) * sin(b) + ipow(a - b, 7) - (2.0 - b) / 4.0;
}
}  // namespace

TEST(Dual, DerivativesMatchCentralDifferences) {
  const double a = 0.7, b = 1.3, h = 1e-6;
  Dual<2> r = sample(Dual<2>::variable(a, 0), Dual<2>::variable(b, 1));
  EXPECT_DOUBLE_EQ(r.v, sample(a, b));
  EXPECT_NEAR(r.d[0], (sample(a + h, b) - sample(a - h, b)) / (2 * h), 1e-8);
  EXPECT_NEAR(r.d[1], (sample(a, b + h) - sample(a, b - h)) / (2 * h), 1e-8);
}

TEST(DofMapTie, TiedDofsMoveTogetherAndTheirResidualsAddUp) {
  DofMap m(3, 2);
  m.constrain_component(0, 0, 0.5);
  m.tie(m.dof(0, 1), m.dof(1, 1));
  m.tie(m.dof(1, 1), m.dof(2, 1));  // chains resolve to the first master
  m.tie(m.dof(0, 0), m.dof(2, 0));  // a fixed master fixes the tied dof alike
  m.finalize();
  ASSERT_EQ(m.n_free(), 2);  // (1, x) and the shared y
  EXPECT_EQ(m.free_index(m.dof(0, 1)), m.free_index(m.dof(2, 1)));
  std::vector<double> u(6, 0.0);
  m.apply_constraints(u);
  EXPECT_DOUBLE_EQ(u[size_t(m.dof(2, 0))], 0.5);
  std::vector<double> s(2, 0.0);
  s[size_t(m.free_index(m.dof(0, 1)))] = 2.0;
  m.add_free(u, s);
  for (int n = 0; n < 3; ++n) EXPECT_DOUBLE_EQ(u[size_t(m.dof(n, 1))], 2.0);
  std::vector<double> r = {0, 1, 0, 2, 0, 3}, rf(2);
  m.restrict(r, rf);
  EXPECT_DOUBLE_EQ(rf[size_t(m.free_index(m.dof(0, 1)))], 6.0);
}
