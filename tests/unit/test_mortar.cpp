// The dual mortar library: D, M, weighted gaps, normals, forces, search, complementarity.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <random>

#include "contact_broker/interface_newton.hpp"
#include "contact_broker/mortar.hpp"
#include "contact_broker/search.hpp"

using namespace asperity::contact;

namespace {
// A lower body's top surface y = y0 (walked right to left: the body lies to the left, below) and
// an upper body's bottom surface (walked left to right), with different node counts.
Surface lower_top(int n, double y0, double x0 = 0, double x1 = 1) {
  Surface s;
  for (int i = 0; i <= n; ++i) s.x.emplace_back(x1 - (x1 - x0) * i / n, y0);
  for (int i = 0; i < n; ++i) s.segments.push_back({i, i + 1});
  return s;
}
Surface upper_bottom(int n, std::function<double(double)> y, double x0 = 0, double x1 = 1) {
  Surface s;
  for (int i = 0; i <= n; ++i) {
    double x = x0 + (x1 - x0) * i / n;
    s.x.emplace_back(x, y(x));
  }
  for (int i = 0; i < n; ++i) s.segments.push_back({i, i + 1});
  return s;
}
}  // namespace

TEST(Mortar, FlatNonMatchingSurfacesAreExact) {
  const double g0 = 0.01;
  Surface slave = lower_top(7, 0.0), master = upper_bottom(
                                         5, [&](double) { return g0; }, -0.1, 1.1);
  MortarCoupling mc = mortar_coupling(slave, master, 0.1);
  double length = 0;
  for (size_t j = 0; j < slave.x.size(); ++j) {
    EXPECT_NEAR((mc.normal[j] - Vec2(0, 1)).norm(), 0, 1e-14);
    double msum = 0;
    for (const auto& [k, m] : mc.M[j]) msum += m;
    EXPECT_NEAR(msum, mc.D[j], 1e-13) << "node " << j;  // master partition of unity
    EXPECT_NEAR(mc.gap[j], g0 * mc.D[j], 1e-15);        // weighted gap of a uniform gap
    length += mc.D[j];
  }
  EXPECT_NEAR(length, 1.0, 1e-14);
  EXPECT_NEAR(mc.D[0], 1.0 / 14, 1e-14);  // end node: half a segment
  EXPECT_NEAR(mc.D[1], 1.0 / 7, 1e-14);
  // Forces balance for any multipliers, and a uniform pressure gives a uniform load.
  std::vector<double> lambda(slave.x.size(), 2.5), fs, fm;
  contact_forces(mc, lambda, fs, fm, int(master.x.size()));
  double sy = 0, my = 0, sx = 0, mx = 0;
  for (size_t j = 0; j < slave.x.size(); ++j) sx += fs[2 * j], sy += fs[2 * j + 1];
  for (size_t k = 0; k < master.x.size(); ++k) mx += fm[2 * k], my += fm[2 * k + 1];
  EXPECT_NEAR(sy, -2.5, 1e-13);  // pressure 2.5 on length 1 pushes the slave down
  EXPECT_NEAR(my, 2.5, 1e-13);
  EXPECT_NEAR(sx + mx, 0, 1e-14);
}

TEST(Mortar, CurvedMasterGapConvergesToTheExactIntegral) {
  // Master: the bottom of a circle of radius R touching y = 0 at x = 0.5: g(x) = R - sqrt(R^2 - (x - 0.5)^2).
  const double R = 2.0;
  auto circle = [&](double x) { return R - std::sqrt(R * R - (x - 0.5) * (x - 0.5)); };
  Surface slave = lower_top(8, 0.0);
  double previous = 1;
  for (int n : {16, 32, 64}) {
    Surface master = upper_bottom(n, circle, -0.2, 1.2);
    MortarCoupling mc = mortar_coupling(slave, master, 0.5, 6);
    // Reference: int N_j g ds on the slave with the exact g (the slave is flat, n = e_y).
    double err = 0;
    for (size_t j = 0; j < slave.x.size(); ++j) {
      double ref = 0, xj = slave.x[j].x(), h = 1.0 / 8;
      for (int q = 0; q < 2000; ++q) {
        double x = xj - h + 2 * h * (q + 0.5) / 2000, N = std::max(0.0, 1 - std::abs(x - xj) / h);
        if (x >= 0 && x <= 1) ref += N * circle(x) * 2 * h / 2000;
      }
      err = std::max(err, std::abs(mc.gap[j] - ref));
    }
    EXPECT_LT(err, previous / 3) << n;  // the master's chord error is O(h^2)
    previous = err;
  }
  // The chord error of the finest master (h = 1.4 / 64) is h^2 / (8 R), weighted by int N_j = 1/8.
  const double h = 1.4 / 64;
  EXPECT_LT(previous, h * h / (8 * R) / 8);
}

TEST(Mortar, ComplementarityActivatesPenetrationAndReleasesSeparation) {
  Surface slave = lower_top(4, 0.0);
  // Master dips below the slave in the middle: penetration there, a gap at the ends.
  Surface master = upper_bottom(
      8, [](double x) { return 0.02 * (x - 0.5) * (x - 0.5) * 16 - 0.01; }, -0.1, 1.1);
  MortarCoupling mc = mortar_coupling(slave, master, 0.2);
  std::vector<double> lambda(slave.x.size(), 0.0), fn(slave.x.size(), 0.0);
  std::vector<char> active;
  int changes = update_multipliers(mc, 100.0, fn, lambda, active);
  EXPECT_GT(changes, 0);
  for (size_t j = 0; j < slave.x.size(); ++j) {
    EXPECT_EQ(bool(active[j]), mc.gap[j] < 0) << j;
    EXPECT_NEAR(lambda[j], std::max(0.0, -100.0 * mc.gap[j]), 1e-14);
  }
  // With the pressure offset f_n, the multiplier relaxes to f_n where the surfaces separate.
  std::vector<double> f(slave.x.size(), 0.3);
  std::vector<double> l2 = lambda;
  update_multipliers(mc, 100.0, f, l2, active);
  for (size_t j = 0; j < slave.x.size(); ++j) {
    if (!active[j]) {
      EXPECT_DOUBLE_EQ(l2[j], 0.3);
    }
  }
  EXPECT_DOUBLE_EQ(complementarity(0.3, 0.3, 0.5, 100.0), 0.0);  // separated, lambda = f_n
  EXPECT_DOUBLE_EQ(complementarity(0.8, 0.3, 0.0, 100.0), 0.0);  // closed, any lambda >= f_n
  EXPECT_GT(complementarity(0.8, 0.3, 0.5, 100.0), 0.0);         // open but pressed: violated
}

TEST(SegmentTree, FindsTheSameSegmentsAsBruteForce) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 10);
  std::vector<Vec2> x;
  std::vector<std::array<int, 2>> segs;
  for (int i = 0; i < 500; ++i) {
    x.emplace_back(u(rng), u(rng));
    x.push_back(x.back() + Vec2(0.3 * (u(rng) - 5) / 5, 0.3 * (u(rng) - 5) / 5));
    segs.push_back({2 * i, 2 * i + 1});
  }
  SegmentTree tree(x, segs);
  for (int q = 0; q < 50; ++q) {
    Box b;
    b.add(Vec2(u(rng), u(rng)));
    b.inflate(0.5);
    std::vector<int> got;
    tree.query(b, got);
    std::sort(got.begin(), got.end());
    std::vector<int> want;
    for (size_t s = 0; s < segs.size(); ++s) {
      Box sb;
      sb.add(x[size_t(segs[s][0])]);
      sb.add(x[size_t(segs[s][1])]);
      if (sb.overlaps(b)) want.push_back(int(s));
    }
    EXPECT_EQ(got, want);
  }
}

TEST(Mortar, SelfIntersectionIsFound) {
  Surface s = lower_top(6, 0.0);
  EXPECT_EQ(self_intersection(s)[0], -1);
  s.x[3] = Vec2(0.9, 0.1);  // segment 3-4 now runs vertically through segment 0-1
  s.x[4] = Vec2(0.9, -0.1);
  EXPECT_GE(self_intersection(s)[0], 0);
}

TEST(Mortar, TinySegmentsStillProject) {
  // 1e4 segments of length 1e-4 at coordinates of order 1: the projection must converge despite
  // round-off (a fixed absolute tolerance once made most of them fail).
  Surface slave = lower_top(10000, 0.0), master = upper_bottom(
                                             13000, [](double) { return 3e-5; }, -0.01, 1.01);
  MortarCoupling mc = mortar_coupling(slave, master, 2e-4);
  double length = 0;
  for (size_t j = 0; j < mc.D.size(); ++j) {
    ASSERT_TRUE(mc.projected[j]) << j;
    length += mc.D[j];
  }
  EXPECT_NEAR(length, 1.0, 1e-10);
}

// The pore-pressure offset f_n (the f^j formula after eq:w_KKT): the pressure integrated over
// the contacting part of the slave surface, weighted by the interpolated nodal flags.
TEST(Mortar, PorePressureOffsetIntegratesOverTheContactingPart) {
  const Surface slave = lower_top(4, 0.0);  // nodes at x = 1, 0.75, 0.5, 0.25, 0
  const std::vector<Vec2> n = nodal_normals(slave);
  const double L = 0.25;
  // All in contact, uniform pressure: f_n = p at every node, the ends included.
  std::vector<double> p(5, 2.0);
  for (double f : pore_pressure_offset(slave, n, p, std::vector<char>(5, 1))) EXPECT_NEAR(f, 2.0, 1e-14);
  // Nodes 0 and 1 in contact, a linear pressure p = 1 + x. Node 1 sees segment 0-1 wholly and
  // segment 1-2 with the weight N_1; node 2 (not in contact) only the latter; nodes 3, 4 none.
  for (size_t j = 0; j < 5; ++j) p[j] = 1 + slave.x[j].x();
  const std::vector<char> act = {1, 1, 0, 0, 0};
  const std::vector<double> f = pore_pressure_offset(slave, n, p, act);
  // Exact integrals on a segment of length L in xi in [0, 1] from node a to node b:
  // int N_a N_b p = L (p_a + p_b) / 12, int N_a N_a p = L (3 p_a + p_b) / 12.
  const double p0 = p[0], p1 = p[1], p2 = p[2];
  EXPECT_NEAR(f[0], (L * (3 * p0 + p1) / 12 + L * (p0 + p1) / 12) / (L / 2), 1e-14);
  EXPECT_NEAR(f[1], (L * (3 * p1 + p0) / 12 + L * (p0 + p1) / 12 + L * (3 * p1 + p2) / 12) / L, 1e-14);
  EXPECT_NEAR(f[2], (L * (p1 + p2) / 12) / L, 1e-14);
  EXPECT_EQ(f[3], 0.0);
  EXPECT_EQ(f[4], 0.0);
  // The update leaves the node next to the contact zone at lambda = f (eq:w_alambda).
  const Surface master = upper_bottom(3, [](double x) { return x < 0.6 ? 0.01 : -0.001; });
  MortarCoupling mc = mortar_coupling(slave, master, 0.2);
  std::vector<double> lambda(5, 0.0);
  std::vector<char> active = act;
  update_multipliers(mc, 100.0, f, lambda, active);
  for (size_t j = 0; j < 5; ++j)
    if (!active[j]) {
      EXPECT_DOUBLE_EQ(lambda[j], f[j]) << j;
    }
}

namespace {
// Two linear elastic "bodies" given by their compliances: positions = reference + C f.
struct LinearBody {
  Surface reference;
  std::vector<double> C;  // row-major 2n x 2n
  Surface at(const std::vector<double>& f) const {
    Surface s = reference;
    const size_t n = 2 * s.x.size();
    for (size_t r = 0; r < n; ++r) {
      double d = 0;
      for (size_t c = 0; c < n; ++c) d += C[r * n + c] * f[c];
      s.x[r / 2][int(r % 2)] += d;
    }
    return s;
  }
};

// An SPD compliance that couples neighbouring nodes (as an elastic body's does).
std::vector<double> coupled_compliance(size_t nodes, double c) {
  const size_t n = 2 * nodes;
  std::vector<double> C(n * n, 0.0);
  for (size_t r = 0; r < n; ++r)
    for (size_t k = 0; k < n; ++k) {
      const double d = std::abs(double(r / 2) - double(k / 2));
      if (r % 2 == k % 2) C[r * n + k] = c * std::exp(-d);
    }
  return C;
}
}  // namespace

// The broker's interface Newton on two linear bodies: a tilted master pressed into a flat slave
// over part of its length. Each step solves the contact conditions on the bodies' linear answer
// (condense, solve_condensed) and the bodies answer the new forces; the steps converge to
// lambda >= 0, g >= 0, lambda g = 0 on the true (re-evaluated) mortar gaps, and fast. (The
// parallel coupling takes two iterations per step: the bodies answer one iteration later.)
TEST(InterfaceNewton, ConvergesToTheContactConditionsOfLinearBodies) {
  LinearBody slave{lower_top(10, 0.0), coupled_compliance(11, 2e-3)};
  LinearBody master{upper_bottom(7, [](double x) { return 0.01 * (2 * x - 1); }, -0.1, 1.1), coupled_compliance(8, 1e-3)};
  const size_t ns = slave.reference.x.size();
  std::vector<double> lambda(ns, 0.0), fn(ns, 0.0), fs(2 * ns, 0.0), fm(2 * master.reference.x.size(), 0.0);
  std::vector<char> active;
  std::vector<double> worst_gap;
  MortarCoupling mc;
  for (int step = 0; step < 5; ++step) {
    mc = mortar_coupling(slave.at(fs), master.at(fm), 0.2);
    double worst = 0;  // the true gaps of the forces the bodies answered
    for (size_t j = 0; j < ns; ++j)
      if (active.size() == ns && active[j]) worst = std::max(worst, std::abs(mc.gap[j] / mc.D[j]));
    if (step > 0) worst_gap.push_back(worst);
    const CondensedContact model = condense(mc, slave.C, master.C, fs, fm);
    const ActiveSetSolve rep = solve_condensed(model, mc, 1.0 / 2e-3, fn, lambda, active);
    EXPECT_TRUE(rep.settled) << "step " << step;
    contact_forces(mc, lambda, fs, fm, int(master.reference.x.size()));
  }
  // Every answered step within 1e-4 of the 0.01 penetration (measured 3e-9, 7e-7, 5e-10, 3e-11:
  // the second step meets the normals the first one turned, which the model holds fixed), then
  // linear convergence by more than 10x per step.
  for (double w : worst_gap) EXPECT_LT(w, 1e-6);
  for (size_t k = 2; k < worst_gap.size(); ++k) EXPECT_LT(worst_gap[k], 0.1 * worst_gap[k - 1]) << "step " << k;
  EXPECT_LT(worst_gap.back(), 1e-10);
  int n_active = 0;
  for (size_t j = 0; j < ns; ++j) {
    const double g = mc.gap[j] / mc.D[j];
    if (active[j]) {
      ++n_active;
      EXPECT_GT(lambda[j], 0) << j;
    } else {
      EXPECT_EQ(lambda[j], 0) << j;
      EXPECT_GT(g, -1e-12) << j;
    }
  }
  EXPECT_GT(n_active, 2);
  EXPECT_LT(n_active, int(ns) - 2);  // part of the surface only
}

// The condensed operator A = dg/dlambda against central differences: multipliers -> forces (at
// the iterate's mortar operators) -> positions (the bodies' compliance) -> re-evaluated weighted
// gaps. Only the rotation of the normals and the sliding of the projections are left out of A;
// at a touching state their effect is second order.
TEST(InterfaceNewton, CondensedOperatorMatchesFiniteDifferences) {
  LinearBody slave{lower_top(6, 0.0), coupled_compliance(7, 2e-3)};
  LinearBody master{upper_bottom(5, [](double x) { return 0.002 * std::sin(3 * x); }, -0.1, 1.1),
                    coupled_compliance(6, 1e-3)};
  const size_t ns = slave.reference.x.size(), nm = master.reference.x.size();
  const std::vector<double> fs0(2 * ns, 0.0), fm0(2 * nm, 0.0);
  const MortarCoupling mc = mortar_coupling(slave.at(fs0), master.at(fm0), 0.2);
  const CondensedContact model = condense(mc, slave.C, master.C, fs0, fm0);
  double largest = 0, worst = 0;
  for (size_t j = 0; j < ns; ++j) {
    const double h = 1e-3;
    auto gaps = [&](double dl) {
      std::vector<double> l(ns, 0.0), fs, fm;
      l[j] = dl;
      contact_forces(mc, l, fs, fm, int(nm));
      return mortar_coupling(slave.at(fs), master.at(fm), 0.2).gap;
    };
    const std::vector<double> up = gaps(h), down = gaps(-h);
    for (size_t i = 0; i < ns; ++i) {
      largest = std::max(largest, std::abs(model.A(long(i), long(j))));
      worst = std::max(worst, std::abs((up[i] - down[i]) / (2 * h) - model.A(long(i), long(j))));
    }
  }
  EXPECT_GT(largest, 1e-5);
  EXPECT_LT(worst, 1e-4 * largest) << "largest " << largest;  // measured 8e-6
  // g0 is the gap the bodies' zero forces give.
  for (size_t i = 0; i < ns; ++i) EXPECT_NEAR(model.g0[long(i)], mc.gap[i], 1e-15);
}
