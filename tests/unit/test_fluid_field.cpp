// The CutFEM fluid field: AD tangents of cell, cut-cell (Nitsche) and face (CIP, ghost penalty)
// patches against finite differences; manufactured-solution errors on fitted and cut meshes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fluid_solver/fluid_field.hpp"
#include "fluid_solver/manufactured.hpp"

using namespace asperity;
using namespace asperity::fluid;

namespace {
cut::BackgroundGrid grid(int n, double x0 = 0, double x1 = 1) {
  cut::BackgroundGrid g;
  for (int i = 0; i <= n; ++i) g.xs.push_back(x0 + (x1 - x0) * i / n), g.ys.push_back(x0 + (x1 - x0) * i / n);
  return g;
}

// Exact velocity on left/bottom/top, exact traction on the right: the pressure is fixed.
FluidSetup mms_setup(int n, bool with_disc) {
  FluidSetup s;
  s.grid = grid(n);
  s.flow = {1.0, 0.05};
  s.exact = vortex_flow(1.0, 0.5, 1.3, s.flow);
  auto ex = s.exact;
  VectorField u = [ex](const Vec2& x, double) { return ex->u(x); };
  for (const char* side : {"left", "bottom", "top"}) s.sides.push_back({side, SideCondition::Type::velocity, u});
  const double mu = s.flow.mu;
  s.sides.push_back({"right", SideCondition::Type::traction, [ex, mu](const Vec2& x, double) {
                       const Eigen::Matrix2d G = ex->grad_u(x);
                       const Vec2 n(1, 0);
                       return Vec2(-ex->p(x) * n + mu * (G + G.transpose()) * n);
                     }});
  if (with_disc) s.bodies.push_back({"disc", cut::circle_polygon({0.47, 0.53}, 0.21, 128)});
  return s;
}

void expect_tangent_matches(const FluidField& f, bool face, int index) {
  std::vector<double> R, K, Rp, Rm;
  if (face) f.face_residual(index, R, &K);
  else f.cell_residual(index, R, &K);
  const int n = int(R.size());
  FluidField& g = const_cast<FluidField&>(f);
  const auto& faces = f.cut_mesh().faces();
  std::vector<int> nodes;
  auto cell_nodes = [&](int c) { for (int a : f.setup().grid.cell_nodes(c)) nodes.push_back(a); };
  if (face) cell_nodes(faces[size_t(index)].first), cell_nodes(faces[size_t(index)].second);
  else cell_nodes(index);
  double scale = 0;
  for (double k : K) scale = std::max(scale, std::abs(k));
  for (int j = 0; j < n; ++j) {
    double& xj = g.state()[size_t(3 * nodes[size_t(j / 3)] + j % 3)];
    const double h = 1e-6 * std::max(1.0, std::abs(xj)), x0 = xj;
    xj = x0 + h;
    if (face) f.face_residual(index, Rp, nullptr); else f.cell_residual(index, Rp, nullptr);
    xj = x0 - h;
    if (face) f.face_residual(index, Rm, nullptr); else f.cell_residual(index, Rm, nullptr);
    xj = x0;
    for (int i = 0; i < n; ++i) {
      // Duplicated nodes of a face patch: perturbing the shared unknown moves both copies, so
      // compare the sum over the copies of column j.
      double ad = K[size_t(i * n + j)];
      if (face)
        for (int j2 = 0; j2 < n; ++j2)
          if (j2 != j && nodes[size_t(j2 / 3)] == nodes[size_t(j / 3)] && j2 % 3 == j % 3) ad += K[size_t(i * n + j2)];
      EXPECT_NEAR(ad, (Rp[size_t(i)] - Rm[size_t(i)]) / (2 * h), 1e-6 * scale) << "entry " << i << ", " << j;
    }
  }
}
}  // namespace

TEST(FluidTangent, CellsCutCellsAndGhostFacesMatchFiniteDifferences) {
  FluidSetup s = mms_setup(8, true);
  s.steady = false;
  FluidField f(s);
  f.initialize(0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  for (double& v : f.state()) v = U(rng);
  int fluid_cell = -1, cut_cell = -1, ghost = f.cut_mesh().ghost_faces().front(), plain = -1;
  for (int c = 0; c < s.grid.n_cells(); ++c) {
    if (f.cut_mesh().cell(c).kind == cut::CellKind::fluid && fluid_cell < 0) fluid_cell = c;
    if (f.cut_mesh().cell(c).kind == cut::CellKind::cut && !f.cut_mesh().cell(c).interface.empty()) cut_cell = c;
  }
  for (int fa : f.cut_mesh().active_faces())
    if (std::find(f.cut_mesh().ghost_faces().begin(), f.cut_mesh().ghost_faces().end(), fa) ==
        f.cut_mesh().ghost_faces().end())
      plain = fa;
  ASSERT_GE(fluid_cell, 0);
  ASSERT_GE(cut_cell, 0);
  ASSERT_GE(plain, 0);
  // A transient step (dt = 0.1) so that every term, the 1/dt parts included, is present.
  f.solve_step(0.1);  // sets dt; the state is then reset to random values again
  for (double& v : f.state()) v = U(rng);
  expect_tangent_matches(f, false, fluid_cell);
  expect_tangent_matches(f, false, cut_cell);
  expect_tangent_matches(f, true, ghost);
  expect_tangent_matches(f, true, plain);
}

TEST(FluidMMS, FittedAndCutMeshesConvergeAtTheExpectedRates) {
  for (bool disc : {false, true}) {
    std::vector<FlowErrors> e;
    for (int n : {8, 16, 32}) {
      FluidField f(mms_setup(n, disc));
      f.initialize(0);
      NewtonReport rep = f.solve_step(0);
      ASSERT_TRUE(rep.converged) << rep.failure << "\n" << rep.history();
      e.push_back(f.errors());
    }
    for (size_t k = 1; k < e.size(); ++k) {
      const double rv = std::log2(e[k - 1].vel_l2 / e[k].vel_l2), rh = std::log2(e[k - 1].vel_h1 / e[k].vel_h1),
                   rp = std::log2(e[k - 1].p_l2 / e[k].p_l2);
      std::printf("%s n=%d: vel_l2 %.3e (%.2f) vel_h1 %.3e (%.2f) p_l2 %.3e (%.2f)\n", disc ? "cut" : "fitted",
                  8 << k, e[k].vel_l2, rv, e[k].vel_h1, rh, e[k].p_l2, rp);
      EXPECT_GT(rv, 1.8);
      EXPECT_GT(rh, 0.9);
      EXPECT_GT(rp, 1.3);
    }
  }
}

