// The CutFEM fluid field: AD tangents of cell, cut-cell (Nitsche) and face (CIP, ghost penalty)
// patches against finite differences; manufactured-solution errors on fitted and cut meshes.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "fluid_test_setups.hpp"
#include "temp_path.hpp"
#include "fem/errors.hpp"
#include "fluid_solver/fluid_field.hpp"
#include "fluid_solver/manufactured.hpp"

using namespace asperity;
using namespace asperity::fluid;
using namespace asperity::fluid::testing;

namespace {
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

// Solves of one coupling window with the block's edge at each of `edges` in turn, back to the
// accepted state in between as the coupling does: the unknowns of each solve.
std::vector<int> window_iterations(FluidField& f, const std::vector<double>& edges) {
  const std::vector<Vec2> still(4, Vec2::Zero());
  const FluidField::Checkpoint cp = f.checkpoint();
  std::vector<int> dofs;
  for (size_t k = 0; k < edges.size(); ++k) {
    if (k) f.restore(cp);
    f.drive_body(0, block(edges[k]), still);
    EXPECT_TRUE(f.solve_step(1).converged) << "iteration " << k + 1;
    dofs.push_back(f.n_free_dofs());
  }
  return dofs;
}

// Errors of the manufactured vortex on the 8, 16, 32 grids: asserts the rates of Q1 with CIP
// (velocity L2 ~2, H1 ~1, pressure L2 above 1.3 unless skipped).
void expect_mms_rates(const char* label, const std::function<FluidSetup(int)>& setup, bool pressure = true) {
  std::vector<FlowErrors> e;
  for (int n : {8, 16, 32}) {
    FluidField f(setup(n));
    f.initialize(0);
    NewtonReport rep = f.solve_step(0);
    ASSERT_TRUE(rep.converged) << rep.failure << "\n" << rep.history();
    e.push_back(f.errors());
  }
  for (size_t k = 1; k < e.size(); ++k) {
    const double rv = std::log2(e[k - 1].vel_l2 / e[k].vel_l2), rh = std::log2(e[k - 1].vel_h1 / e[k].vel_h1),
                 rp = std::log2(e[k - 1].p_l2 / e[k].p_l2);
    std::printf("%s n=%d: vel_l2 %.3e (%.2f) vel_h1 %.3e (%.2f) p_l2 %.3e (%.2f)\n", label, 8 << k, e[k].vel_l2, rv,
                e[k].vel_h1, rh, e[k].p_l2, rp);
    EXPECT_GT(rv, 1.8) << label;
    EXPECT_GT(rh, 0.9) << label;
    if (pressure) {
      EXPECT_GT(rp, 1.3) << label;
    }
  }
}

void expect_tangent_matches(const FluidField& f, bool face, int index) {
  std::vector<double> R, K, Rp, Rm;
  if (face) f.face_residual(index, R, &K);
  else f.cell_residual(index, R, &K);
  const int n = int(R.size());
  FluidField& g = const_cast<FluidField&>(f);
  const auto& faces = f.cut_mesh().faces();
  std::vector<int> nodes;
  auto cell_nodes = [&](int c) {
    for (int a : f.setup().grid.cell_nodes(c)) nodes.push_back(a);
  };
  if (face) cell_nodes(faces[size_t(index)].first), cell_nodes(faces[size_t(index)].second);
  else cell_nodes(index);
  double scale = 0;
  for (double k : K) scale = std::max(scale, std::abs(k));
  for (int j = 0; j < n; ++j) {
    double& xj = g.state()[size_t(3 * nodes[size_t(j / 3)] + j % 3)];
    const double h = 1e-6 * std::max(1.0, std::abs(xj)), x0 = xj;
    xj = x0 + h;
    if (face) f.face_residual(index, Rp, nullptr);
    else f.cell_residual(index, Rp, nullptr);
    xj = x0 - h;
    if (face) f.face_residual(index, Rm, nullptr);
    else f.cell_residual(index, Rm, nullptr);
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

namespace {

// A fluid cell, a cut cell, a ghost face and a plain face at a random transient state.
void expect_cell_and_face_tangents_match(FluidSetup s) {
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

}  // namespace

TEST(FluidTangent, CellsCutCellsAndGhostFacesMatchFiniteDifferences) {
  expect_cell_and_face_tangents_match(mms_setup(8, true));
}

TEST(FluidTangent, GradDivTermsMatchFiniteDifferences) {
  FluidSetup s = mms_setup(8, true);
  s.stabilisation.grad_div = 0.7;  // a volume term and a change of the pressure weight
  expect_cell_and_face_tangents_match(s);
}

// The Nitsche penalty on the mean of u - g over a cut cell's pieces of a body (the default) and at
// every quadrature point: exact tangents, the penalty's dependence on the speed included.
TEST(FluidTangent, MeanAndPointwiseNitschePenaltiesMatchFiniteDifferences) {
  for (bool mean : {true, false}) {
    SCOPED_TRACE(mean ? "mean" : "pointwise");
    FluidSetup s = mms_setup(8, true);
    s.stabilisation.nitsche_mean_penalty = mean;
    s.stabilisation.nitsche = 30;
    expect_cell_and_face_tangents_match(s);
  }
}

TEST(FluidMMS, FittedAndCutMeshesConvergeAtTheExpectedRates) {
  expect_mms_rates("fitted", [](int n) { return mms_setup(n, false); });
  expect_mms_rates("cut", [](int n) { return mms_setup(n, true); });
}

// The symmetric (adjoint-consistent) Nitsche variant: exact tangent on a cut cell, and the rates
// of the skew one on the cut grids.
TEST(FluidMMS, SymmetricNitscheHasAnExactTangentAndConverges) {
  {
    FluidSetup s = mms_setup(8, true);
    s.stabilisation.nitsche_adjoint = -1;
    FluidField f(s);
    f.initialize(0);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> U(-1, 1);
    for (double& v : f.state()) v = U(rng);
    int cut_cell = -1;
    for (int c = 0; c < s.grid.n_cells(); ++c)
      if (f.cut_mesh().cell(c).kind == cut::CellKind::cut && !f.cut_mesh().cell(c).interface.empty()) cut_cell = c;
    ASSERT_GE(cut_cell, 0);
    expect_tangent_matches(f, false, cut_cell);
  }
  expect_mms_rates(
      "symmetric",
      [](int n) {
        FluidSetup s = mms_setup(n, true);
        s.stabilisation.nitsche_adjoint = -1;
        return s;
      },
      false);
}

TEST(FluidForces, NodalForcesSumToTheBodyForce) {
  FluidSetup s = mms_setup(16, true);
  FluidField f(s);
  f.initialize(0);
  ASSERT_TRUE(f.solve_step(0).converged);
  Vec2 sum = Vec2::Zero();
  for (const Vec2& F : f.body_nodal_forces(0)) sum += F;
  const Vec2 total = f.body_force(0);
  EXPECT_GT(total.norm(), 1e-3);
  EXPECT_NEAR((sum - total).norm(), 0, 1e-12 * total.norm());
}

TEST(FluidTime, DecayingVortexConvergesAtSecondOrderWithBdf2) {
  // Taylor-Green-type decaying vortex, an exact Navier-Stokes solution without forcing:
  // u = (sin kx cos ky, -cos kx sin ky) F, p = rho/4 (cos 2kx + cos 2ky) F^2, F = exp(-2 nu k^2 t).
  const double k = M_PI, rho = 1, mu = 0.2, T = 0.5;  // decay rate 2 mu k^2 / rho = 3.9
  auto F = [=](double t) { return std::exp(-2 * mu / rho * k * k * t); };
  auto u = [=](const Vec2& x, double t) -> Vec2 {
    return Vec2(std::sin(k * x.x()) * std::cos(k * x.y()), -std::cos(k * x.x()) * std::sin(k * x.y())) * F(t);
  };
  // Self-convergence in time on one grid: differences of successive halvings of dt remove the
  // spatial error, which would otherwise floor the comparison with the exact solution.
  std::vector<double> err;
  std::vector<std::vector<double>> states;
  for (double dt : {0.1, 0.05, 0.025, 0.0125}) {
    FluidSetup s;
    s.grid = grid(32);
    s.flow = {rho, mu};
    s.steady = false;
    s.bdf2 = true;
    for (const char* side : {"left", "right", "bottom", "top"})
      s.sides.push_back({side, SideCondition::Type::velocity, u});
    auto ex = std::make_shared<ExactFlow>();  // the solution at T, for the error; no forcing
    ex->u = [=](const Vec2& x) { return Vec2(u(x, T)); };
    ex->grad_u = [=](const Vec2& x) {
      Eigen::Matrix2d G;
      G << k * std::cos(k * x.x()) * std::cos(k * x.y()), -k * std::sin(k * x.x()) * std::sin(k * x.y()),
          k * std::sin(k * x.x()) * std::sin(k * x.y()), -k * std::cos(k * x.x()) * std::cos(k * x.y());
      return Eigen::Matrix2d(G * F(T));
    };
    ex->p = [=](const Vec2& x) { return rho / 4 * (std::cos(2 * k * x.x()) + std::cos(2 * k * x.y())) * F(T) * F(T); };
    ex->force = [](const Vec2&) { return Vec2(0, 0); };
    s.exact = ex;
    FluidField f(s);
    f.initialize(0);
    f.set_initial_velocity(u);
    for (int n = 1; n <= int(std::lround(T / dt)); ++n) {
      ASSERT_TRUE(f.solve_step(n * dt).converged);
      f.accept_step();
    }
    err.push_back(f.errors().vel_l2);
    states.push_back(f.state());
  }
  auto diff = [&](size_t a, size_t b) {
    double d = 0;
    for (size_t i = 0; i < states[a].size(); ++i) d += std::pow(states[a][i] - states[b][i], 2) * (i % 3 != 2);
    return std::sqrt(d);
  };
  const double r1 = std::log2(diff(0, 1) / diff(1, 2)), r2 = std::log2(diff(1, 2) / diff(2, 3));
  std::printf(
      "decaying vortex, BDF2: vel_l2 against exact %.3e %.3e %.3e %.3e; temporal self-convergence rates %.2f %.2f\n",
      err[0], err[1], err[2], err[3], r1, r2);
  EXPECT_GT(r1, 1.8);
  EXPECT_GT(r2, 1.8);
}

TEST(FluidSides, SlipWallsCarryAUniformStream) {
  // Uniform inflow between slip walls (only u.n = 0 prescribed): the exact solution is the
  // uniform stream at constant pressure; with no-slip walls it would not be.
  for (bool slip : {true, false}) {
    FluidSetup s;
    s.grid = grid(12);
    s.flow = {1.0, 0.01};
    VectorField U = [](const Vec2&, double) { return Vec2(0.7, 0); };
    VectorField zero = [](const Vec2&, double) { return Vec2(0, 0); };
    s.sides.push_back({"left", SideCondition::Type::velocity, U});
    s.sides.push_back({"right", SideCondition::Type::do_nothing, {}});
    for (const char* w : {"bottom", "top"}) {
      SideCondition sc{w, SideCondition::Type::velocity, zero};
      if (slip) sc.components = SideCondition::Components::normal;
      s.sides.push_back(sc);
    }
    FluidField f(s);
    f.initialize(0);
    ASSERT_TRUE(f.solve_step(0).converged);
    double dev = 0;
    for (double x : {0.3, 0.6, 0.9})
      for (double y : {0.0, 0.25, 0.5, 1.0}) dev = std::max(dev, (f.velocity({x, y}) - Vec2(0.7, 0)).norm());
    if (slip) EXPECT_LT(dev, 1e-9);
    else EXPECT_GT(dev, 0.1);
  }
}

TEST(FluidDriven, DrivenBoundaryEqualsPrescribedMotion) {
  // A square translating at constant velocity: once with prescribed motion, once driven vertex by
  // vertex (as a coupled solid would), over three quasi-static steps: same forces.
  auto setup = [] {
    FluidSetup s;
    s.grid = grid(24);
    s.flow = {1.0, 0.05};
    s.steady = true;
    s.sides.push_back({"top", SideCondition::Type::do_nothing, {}});
    for (const char* w : {"left", "right", "bottom"})
      s.sides.push_back({w, SideCondition::Type::velocity, [](const Vec2&, double) { return Vec2(0, 0); }});
    EmbeddedBody b;
    b.name = "square";
    b.vertices = {{0.3, 0.3}, {0.6, 0.32}, {0.58, 0.6}, {0.31, 0.57}};
    b.centre = {0.45, 0.45};
    b.offset = [](double t) { return Vec2(0.02 * t, -0.01 * t); };
    s.bodies.push_back(b);
    return s;
  };
  FluidField a(setup()), d(setup());
  a.initialize(0), d.initialize(0);
  for (int n = 1; n <= 3; ++n) {
    const double t = n * 1.0;
    std::vector<Vec2> v = a.setup().bodies[0].vertices_at(t), vel(v.size(), Vec2(0.02, -0.01));
    d.drive_body(0, v, vel);
    ASSERT_TRUE(a.solve_step(t).converged);
    ASSERT_TRUE(d.solve_step(t).converged);
    a.accept_step(), d.accept_step();
    const Vec2 fa = a.body_force(0), fd = d.body_force(0);
    EXPECT_GT(fa.norm(), 1e-3);
    EXPECT_NEAR((fa - fd).norm(), 0, 1e-6 * fa.norm()) << "step " << n;
  }
}

TEST(FluidDriven, CellsOfAWindowAreRetainedUntilTheStepIsAccepted) {
  // Coupling iterations of one window move a block's bottom edge across a grid line and back (the
  // row below goes from 4 % fluid to covered). Once retained, the row stays active as ghost-only
  // cells: the solve converges, the force differs from the plain field's only by the ghost
  // penalty on the kept row's faces (0.6 % on this h = 0.05 grid), and the next step starts from
  // its own cut again.
  const std::vector<Vec2> still(4, Vec2::Zero());
  FluidField kept(block_channel(0.402, 0)), plain(block_channel(0.402, 0));
  kept.retain_cells_within_step(true);
  kept.initialize(0), plain.initialize(0);
  // Iterations of one window flip the edge back and forth; the second change engages retention.
  const std::vector<int> dofs = window_iterations(kept, {0.402, 0.398, 0.402, 0.398});
  EXPECT_LT(dofs[1], dofs[0]);  // the first change and the second are taken as they come
  EXPECT_EQ(dofs[2], dofs[0]);
  const int dofs_first = dofs[0];
  plain.drive_body(0, block(0.398), still);
  ASSERT_TRUE(plain.solve_step(1).converged);
  EXPECT_EQ(kept.n_free_dofs(), dofs_first);  // nothing dropped within the window
  EXPECT_GT(kept.n_free_dofs(), plain.n_free_dofs());
  EXPECT_EQ(kept.cut_mesh().statistics().retained, 10);  // the row under the block
  const Vec2 fk = kept.body_force(0), fp = plain.body_force(0);
  EXPECT_GT(fp.norm(), 1e-2);
  EXPECT_NEAR((fk - fp).norm(), 0, 1e-2 * fp.norm());
  kept.accept_step();
  kept.drive_body(0, block(0.398), still);
  ASSERT_TRUE(kept.solve_step(2).converged);  // a new step: its own cut only
  EXPECT_EQ(kept.n_free_dofs(), plain.n_free_dofs());
  EXPECT_EQ(kept.cut_mesh().statistics().retained, 0);
}

TEST(FluidDriven, AggregatedCellsStayAggregatedWithinARetainingStep) {
  // Coupling iterations of one window move a block's bottom edge so that the row under it holds
  // 1 % or 3 % fluid, either side of the aggregation threshold (2 %). Once retention engages (the
  // second change), a cell aggregated in a solve of the window stays aggregated: the operator no
  // longer flips with the iterate, and the next step starts from its own cut again.
  const std::vector<Vec2> still(4, Vec2::Zero());
  FluidField kept(block_channel(0.4015, 0.02)), plain(block_channel(0.4015, 0.02));
  kept.retain_cells_within_step(true);
  kept.initialize(0), plain.initialize(0);
  const std::vector<int> dofs = window_iterations(kept, {0.4015, 0.4005, 0.4015, 0.4005, 0.4015});
  EXPECT_LT(dofs[1], dofs[0]);  // aggregated: the row's outer nodes drop out
  EXPECT_EQ(dofs[2], dofs[0]);  // the first two changes are taken as they come
  EXPECT_EQ(dofs[3], dofs[1]);
  EXPECT_EQ(dofs[4], dofs[1]);  // 3 % fluid, yet still aggregated within the window
  plain.drive_body(0, block(0.4015), still);
  ASSERT_TRUE(plain.solve_step(1).converged);
  EXPECT_EQ(plain.n_free_dofs(), dofs[0]);
  const Vec2 fk = kept.body_force(0), fp = plain.body_force(0);
  EXPECT_GT(fp.norm(), 1e-2);
  EXPECT_NEAR((fk - fp).norm(), 0, 1e-2 * fp.norm());
  kept.accept_step();
  kept.drive_body(0, block(0.4015), still);
  ASSERT_TRUE(kept.solve_step(2).converged);  // a new step: its own cut and hosts
  EXPECT_EQ(kept.n_free_dofs(), dofs[0]);
}

TEST(FluidMMS, GradDivKeepsTheRates) {
  // Grad-div vanishes on the exact (divergence-free) flow: with nu_gd = 10 mu the cut MMS keeps
  // its rates (the term is consistent; docs/fluid.md, "Water-like fluids at rest").
  expect_mms_rates("grad-div", [](int n) {
    FluidSetup s = mms_setup(n, true);
    s.stabilisation.grad_div = 10 * s.flow.mu;
    return s;
  });
}

TEST(FluidMMS, FadedGhostPenaltyKeepsTheRates) {
  expect_mms_rates("faded", [](int n) {
    FluidSetup s = mms_setup(n, true);
    s.stabilisation.ghost_full_below = 0.5;
    return s;
  });
}

TEST(FluidForces, FadedGhostPenaltyIsContinuousWhenABodyEntersAFluidCell) {
  // A diamond's lower vertex crosses a grid line by 2e-7: the cell below becomes cut with a fluid
  // fraction of 1 - 1e-11. With the full ghost penalty its faces switch on at once and the force
  // jumps by 7e-4 (steady) and 1.4e-3 (transient); faded, their weight starts at ~0 and the force
  // moves by as much as the geometry (~1e-6).
  auto force = [](double full, double y_vertex, bool transient) {
    FluidSetup s = channel({"diamond", {{0.525, y_vertex}, {0.63, 0.56}, {0.525, 0.71}, {0.42, 0.56}}});
    s.steady = !transient;
    s.stabilisation.ghost_full_below = full;
    FluidField f(s);
    f.initialize(0);
    EXPECT_TRUE(f.solve_step(transient ? 0.01 : 0).converged);
    return f.body_force(0);
  };
  for (bool transient : {false, true}) {
    const Vec2 above = force(1, 0.4000001, transient), below = force(1, 0.3999999, transient);
    const Vec2 above_f = force(0.5, 0.4000001, transient), below_f = force(0.5, 0.3999999, transient);
    const double jump = (above - below).norm() / above.norm(), jump_f = (above_f - below_f).norm() / above_f.norm();
    std::printf("%s: force jump full %.3e, faded %.3e (forces %.6f %.6f)\n", transient ? "transient" : "steady", jump,
                jump_f, above_f.x(), above_f.y());
    EXPECT_GT(jump, 1e-4);
    EXPECT_LT(jump_f, 1e-5);
  }
}

TEST(FluidDriven, AStepRedoneSmallerForgetsTheRetainedCells) {
  // A coupling cut-back redoes the window at half size: the cells the larger step's iterates
  // covered are not kept for it.
  FluidField kept(block_channel(0.402, 0));
  kept.retain_cells_within_step(true);
  kept.initialize(0);
  const FluidField::Checkpoint cp = kept.checkpoint();
  window_iterations(kept, {0.402, 0.398, 0.402, 0.398});
  EXPECT_EQ(kept.cut_mesh().statistics().retained, 10);
  kept.restore(cp);
  kept.drive_body(0, block(0.398), std::vector<Vec2>(4, Vec2::Zero()));
  ASSERT_TRUE(kept.solve_step(0.5).converged);
  EXPECT_EQ(kept.cut_mesh().statistics().retained, 0);
}

// Restart files: the block channel (dynamic) resumed from a state file on the same grid repeats
// the uninterrupted run; on another grid a linear field is carried over exactly (bilinear
// interpolation, and extrapolation at nodes that were inside the body on the old grid).
TEST(FluidRestart, TheSameGridResumesTheRunExactly) {
  auto setup = [] {
    FluidSetup s = block_channel(0.52, 0.01);
    s.steady = false;
    return s;
  };
  const std::string path = test_temp_path("fluid_restart.state");
  auto step = [](FluidField& f, int k) {
    std::vector<Vec2> v = block(0.52 - 0.004 * k), w(v.size(), Vec2(0, -0.4));
    f.drive_body(0, v, w);
    ASSERT_TRUE(f.solve_step(0.01 * k).converged);
    f.accept_step();
  };
  FluidField a(setup()), b(setup());
  a.initialize(0);
  for (int k = 1; k <= 2; ++k) step(a, k);
  StateFile s;
  a.save_state(s);
  s.write(path);
  for (int k = 3; k <= 4; ++k) step(a, k);
  b.initialize(0.02);
  b.load_state(StateFile::read(path));
  EXPECT_DOUBLE_EQ(b.time(), 0.02);
  for (int k = 3; k <= 4; ++k) step(b, k);
  ASSERT_EQ(a.state().size(), b.state().size());
  for (size_t i = 0; i < a.state().size(); ++i) EXPECT_DOUBLE_EQ(a.state()[i], b.state()[i]) << i;
  // A body's boundary that lost a velocity (or half a point) is a damaged file, not a crash.
  for (size_t drop : {1, 2}) {
    StateFile damaged = s;
    std::vector<double> w = s.get("body.block.velocities");
    w.resize(w.size() - drop);
    damaged.put("body.block.velocities", w);
    FluidField c(setup());
    c.initialize(0.02);
    try {
      c.load_state(damaged);
      ADD_FAILURE() << "a damaged boundary was loaded";
    } catch (const UserError& e) {
      EXPECT_NE(
          std::string(e.what()).find(drop == 1 ? "entry 'body.block.velocities' holds 7 values, not a multiple of 2"
                                               : "entry 'body.block.vertices' holds 4 vertices of the body, with 3 "
                                                 "velocities"),
          std::string::npos)
          << e.what();
    }
  }
}

TEST(FluidRestart, AnotherGridTakesALinearFieldExactly) {
  auto linear = [](const Vec2& x) { return Eigen::Vector3d(0.3 + 0.7 * x.x() - 0.2 * x.y(), -0.1 + 0.5 * x.y(), 0.0); };
  auto setup = [&](int n) {
    FluidSetup s = block_channel(0.52, 0);
    s.grid = grid(n);
    s.steady = false;
    for (SideCondition& c : s.sides)
      if (c.type == SideCondition::Type::velocity)
        c.value = [&](const Vec2& x, double) { return Vec2(linear(x).x(), linear(x).y()); };
    return s;
  };
  FluidField coarse(setup(14));
  coarse.initialize(0);
  for (int n = 0; n < coarse.setup().grid.n_nodes(); ++n)
    for (int k = 0; k < 3; ++k) coarse.state()[size_t(3 * n + k)] = linear(coarse.setup().grid.node_point(n))[k];
  coarse.accept_step();
  StateFile s;
  coarse.save_state(s);
  FluidField fine(setup(23));
  fine.initialize(0);
  fine.load_state(s);
  const cut::BackgroundGrid& g = fine.setup().grid;
  int checked = 0;
  for (int n = 0; n < g.n_nodes(); ++n) {
    const Vec2 p = g.node_point(n);
    if (fine.state()[size_t(3 * n)] == 0 && fine.state()[size_t(3 * n + 1)] == 0) continue;  // not fluid
    for (int k = 0; k < 2; ++k) EXPECT_NEAR(fine.state()[size_t(3 * n + k)], linear(p)[k], 1e-13) << p.transpose();
    ++checked;
  }
  EXPECT_GT(checked, 400);
}

TEST(FluidTangent, PoroLayerInterfaceTermsMatchFiniteDifferences) {
  // eq:w_fpi at the cut cells of a porous block with skeleton velocity, seepage and a
  // permeability that vary along the outline (kappa > 0), and with the Saffman option.
  for (bool saffman : {false, true}) {
    FluidSetup s = mms_setup(8, false);
    EmbeddedBody b;
    b.name = "layer";
    b.vertices = {{0.2, 0.23}, {0.8, 0.27}, {0.77, 0.61}, {0.24, 0.58}};
    b.driven = true;
    b.porous = EmbeddedBody::Porous{};
    b.porous->saffman = saffman;
    s.bodies.push_back(b);
    s.steady = false;
    FluidField f(s);
    f.initialize(0);
    f.drive_body(0, b.vertices, {{0.1, -0.2}, {0.3, 0.1}, {-0.2, 0.05}, {0.0, 0.4}});
    f.drive_porous(0, {{0.05, 0.1}, {-0.2, 0.1}, {0.3, -0.1}, {0.1, 0.2}}, {0.01, 0.03, 0.002, 0.02});
    f.solve_step(0.1);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> U(-1, 1);
    for (double& v : f.state()) v = U(rng);
    int checked = 0;
    for (int c = 0; c < s.grid.n_cells() && checked < 4; ++c)
      if (f.cut_mesh().cell(c).kind == cut::CellKind::cut && !f.cut_mesh().cell(c).interface.empty()) {
        expect_tangent_matches(f, false, c);
        ++checked;
      }
    EXPECT_EQ(checked, 4);
  }
}

TEST(FluidSides, AUniformPressureIsExactWhereABodyMeetsATractionSide) {
  // Traction sides at the same pressure, slip walls, and a block that reaches through the left
  // side off the grid lines: the fluid at rest is the discrete solution (the traction side is
  // integrated over its fluid part only; point-by-point masking drove a spurious corner flow).
  FluidSetup s;
  s.grid = grid(10);
  s.flow = {1000.0, 1e-3};
  s.steady = true;
  const double p = 100;
  for (const char* side : {"left", "right"}) {
    SideCondition sc{side, SideCondition::Type::traction, [p, side](const Vec2&, double) {
                       return Vec2(std::string(side) == "left" ? p : -p, 0);
                     }};
    sc.components = SideCondition::Components::normal;
    s.sides.push_back(sc);
  }
  for (const char* w : {"bottom", "top"}) {
    SideCondition sc{w, SideCondition::Type::velocity, [](const Vec2&, double) { return Vec2(0, 0); }};
    sc.components = SideCondition::Components::normal;
    s.sides.push_back(sc);
  }
  EmbeddedBody b;
  b.name = "block";
  b.vertices = {{-0.2, 0.27}, {0.43, 0.27}, {0.43, 0.61}, {-0.2, 0.61}};
  b.beyond_box = true;
  s.bodies.push_back(b);
  FluidField f(s);
  f.initialize(0);
  ASSERT_TRUE(f.solve_step(1).converged);
  double u_max = 0, p_err = 0;
  for (int n = 0; n < 121; ++n) {
    const Vec2 x(0.1 * (n % 11), 0.1 * (n / 11));
    const bool in_block = x.x() < 0.43 && x.y() > 0.27 && x.y() < 0.61;
    if (in_block) continue;
    u_max = std::max(u_max, f.velocity(x).norm());
    p_err = std::max(p_err, std::abs(f.pressure(x) - p));
  }
  const double u_scale = p * 0.1 / s.flow.mu;  // the velocity a pressure p drives over a cell
  EXPECT_LT(u_max, 1e-13 * u_scale);
  EXPECT_LT(p_err, 1e-10 * p);
}
