// The solid field's coupling interface: interface meshes, nodal force input, positions and
// velocities, checkpoint/restore, restart files.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>

#include "compliance_check.hpp"
#include "temp_path.hpp"
#include "fem/structured_mesh.hpp"
#include "solid_solver/solid_field.hpp"
#include "solid_solver/state_transfer.hpp"

using namespace asperity;
using namespace asperity::solid;

namespace {
SolidSetup cantilever(bool dynamic, bool bdf2 = false) {
  SolidSetup s;
  s.bdf2 = bdf2;
  s.mesh = make_structured_quad_mesh(rectangle({0, 0}, {4, 1}, 8, 2));
  s.material = make_neo_hookean({100.0, 0.3});
  s.density = 1.0;
  s.dynamic = dynamic;
  s.theta = 0.5;
  DirichletCondition clamp;
  clamp.boundary = "left";
  clamp.value = {Expression::constant(0), Expression::constant(0)};
  s.dirichlet = {clamp};
  return s;
}

// The same mesh with its nodes numbered backwards: a restart onto it takes the moving path.
SolidSetup numbered_backwards(SolidSetup s) {
  Mesh<2>& m = s.mesh;
  const int nn = m.n_nodes();
  std::reverse(m.nodes.begin(), m.nodes.end());
  for (auto& cell : m.cells)
    for (int& n : cell) n = nn - 1 - n;
  for (auto& [name, set] : m.node_sets)
    for (int& n : set) n = nn - 1 - n;
  return s;
}

// The displacement of the cantilever's top right corner.
Eigen::Vector2d tip(const SolidField& f) {
  const int n = f.mesh().nearest_node({4, 1});
  return {f.displacement()[size_t(2 * n)], f.displacement()[size_t(2 * n + 1)]};
}
}  // namespace

TEST(SolidInterface, MeshSegmentsKeepTheBodyOnTheLeft) {
  SolidField f(cantilever(false));
  InterfaceMesh im = f.interface_mesh("top");
  ASSERT_EQ(im.nodes.size(), 9u);
  ASSERT_EQ(im.segments.size(), 8u);
  for (const auto& s : im.segments) {
    Eigen::Vector2d a = f.mesh().nodes[size_t(im.nodes[size_t(s[0])])];
    Eigen::Vector2d b = f.mesh().nodes[size_t(im.nodes[size_t(s[1])])];
    EXPECT_LT(b.x(), a.x());  // the top is walked right to left: the body (below) is on the left
  }
}

TEST(SolidInterface, NodalForcesActLikeTheEquivalentTraction) {
  // A uniform traction on the right edge, once as a load condition, once as interface forces.
  SolidSetup with_load = cantilever(false);
  LoadCondition pull;
  pull.boundary = "right";
  pull.value = {Expression::constant(2.0), Expression::constant(-1.0)};
  with_load.loads = {pull};
  SolidField a(std::move(with_load));
  a.initialize(0);
  ASSERT_TRUE(a.solve_step(1).converged);
  a.accept_step();

  SolidField b(cantilever(false));
  b.initialize(0);
  InterfaceMesh im = b.interface_mesh("right");
  std::vector<double> forces(2 * im.nodes.size(), 0.0);
  for (const auto& s : im.segments) {
    double len =
        (b.mesh().nodes[size_t(im.nodes[size_t(s[0])])] - b.mesh().nodes[size_t(im.nodes[size_t(s[1])])]).norm();
    for (int end : s) {
      forces[size_t(2 * end)] += 2.0 * len / 2;
      forces[size_t(2 * end + 1)] += -1.0 * len / 2;
    }
  }
  b.set_interface_forces("right", forces);
  ASSERT_TRUE(b.solve_step(1).converged);
  b.accept_step();
  auto pa = a.interface_positions("right"), pb = b.interface_positions("right");
  for (size_t i = 0; i < pa.size(); ++i) EXPECT_NEAR(pa[i], pb[i], 1e-12);
  EXPECT_THROW(b.set_interface_forces("right", std::vector<double>(3, 0.0)), UserError);
}

TEST(SolidCheckpoint, RestoreRepeatsAStepExactly) {
  for (bool bdf2 : {false, true}) {
    SCOPED_TRACE(bdf2 ? "bdf2" : "theta");
    SolidSetup s = cantilever(true, bdf2);
    s.initial_velocity = {Expression::constant(0), Expression::parse("0.1*x", {"x", "y"})};
    SolidField f(std::move(s));
    f.initialize(0);
    for (int k = 1; k <= 3; ++k) {
      ASSERT_TRUE(f.solve_step(0.01 * k).converged);
      f.accept_step();
    }
    SolidField::Checkpoint cp = f.checkpoint();
    ASSERT_TRUE(f.solve_step(0.04).converged);
    f.accept_step();
    std::vector<double> u1(f.displacement().begin(), f.displacement().end());
    auto v1 = f.interface_velocities("right");
    // Wander off with a different step and forces, then come back.
    std::vector<double> forces(2 * f.interface_mesh("right").nodes.size(), 0.3);
    f.set_interface_forces("right", forces);
    ASSERT_TRUE(f.solve_step(0.07).converged);
    f.accept_step();
    f.restore(cp);
    EXPECT_DOUBLE_EQ(f.time(), 0.03);
    std::fill(forces.begin(), forces.end(), 0.0);
    f.set_interface_forces("right", forces);
    ASSERT_TRUE(f.solve_step(0.04).converged);
    f.accept_step();
    for (size_t i = 0; i < u1.size(); ++i) EXPECT_DOUBLE_EQ(f.displacement()[i], u1[i]);
    auto v2 = f.interface_velocities("right");
    for (size_t i = 0; i < v1.size(); ++i) EXPECT_DOUBLE_EQ(v1[i], v2[i]);
  }
}

TEST(SolidRestart, AStateFileResumesTheRunExactly) {
  auto run = [](SolidField& f, int from, int to) {
    for (int k = from; k <= to; ++k) {
      std::vector<double> forces(2 * f.interface_mesh("right").nodes.size(), 0.2 * k);
      f.set_interface_forces("right", forces);
      ASSERT_TRUE(f.solve_step(0.01 * k).converged);
      f.accept_step();
    }
  };
  for (bool bdf2 : {false, true}) {
    SCOPED_TRACE(bdf2 ? "bdf2" : "theta");
    SolidField a(cantilever(true, bdf2)), b(cantilever(true, bdf2));
    a.initialize(0);
    run(a, 1, 3);
    StateFile s;
    a.save_state(s);
    const std::string path = test_temp_path("solid_restart.state");
    s.write(path);
    run(a, 4, 6);
    b.initialize(0.03);
    b.load_state(StateFile::read(path));
    EXPECT_DOUBLE_EQ(b.time(), 0.03);
    run(b, 4, 6);
    for (size_t i = 0; i < a.displacement().size(); ++i) EXPECT_DOUBLE_EQ(a.displacement()[i], b.displacement()[i]);
    for (size_t i = 0; i < a.velocity().size(); ++i) EXPECT_DOUBLE_EQ(a.velocity()[i], b.velocity()[i]);
  }
}

TEST(SolidRestart, AStateMovesOntoAFinerMeshWithItsInterfaceLoad) {
  // A uniform axial pull on the right end, as consistent nodal forces of each mesh, for three steps;
  // the 8 x 2 state then goes on on 16 x 4 (c) beside a 16 x 4 run from the start (d). The moved
  // state is the coarse one at its nodes, and continuing it, the tip stays about as near d as the
  // coarse run was at the restart. Then the sharp test: the same mesh numbered backwards takes the
  // moving path too, and must go on exactly as the original (the theta scheme's old force is
  // rebuilt from the moved state and the moved interface load: without the load, it does not).
  auto load = [](SolidField& f, double tau) {  // an axial pull tau per length
    const std::vector<int>& nodes = f.interface_mesh("right").nodes;
    std::vector<double> y, forces(2 * nodes.size(), 0.0);
    for (int n : nodes) y.push_back(f.mesh().nodes[size_t(n)].y());
    std::vector<double> sorted = y;
    std::sort(sorted.begin(), sorted.end());
    for (size_t k = 0; k < nodes.size(); ++k) {
      const size_t j = size_t(std::lower_bound(sorted.begin(), sorted.end(), y[k]) - sorted.begin());
      const double below = j > 0 ? sorted[j] - sorted[j - 1] : 0,
                   above = j + 1 < sorted.size() ? sorted[j + 1] - sorted[j] : 0;
      forces[2 * k] = tau * 0.5 * (below + above);
    }
    f.set_interface_forces("right", forces);
  };
  auto run = [&](SolidField& f, int from, int to) {
    for (int k = from; k <= to; ++k) {
      load(f, k <= 3 ? 20.0 * k : 60.0);
      ASSERT_TRUE(f.solve_step(0.01 * k).converged);
      f.accept_step();
    }
  };
  auto fine = [] {
    SolidSetup s = cantilever(true);
    s.mesh = make_structured_quad_mesh(rectangle({0, 0}, {4, 1}, 16, 4));
    return s;
  };
  SolidField a(cantilever(true)), c(fine()), d(fine());
  a.initialize(0);
  d.initialize(0);
  run(a, 1, 3);
  run(d, 1, 3);
  StateFile s;
  a.save_state(s);
  c.initialize(0.03);
  c.load_state(s);
  EXPECT_DOUBLE_EQ(c.time(), 0.03);
  EXPECT_NEAR((tip(c) - tip(a)).norm(), 0.0, 1e-14);
  // A node between two coarse ones takes their mean (the coarse field is bilinear there).
  const int mid = c.mesh().nearest_node({0.25, 1}), left = a.mesh().nearest_node({0, 1}),
            right = a.mesh().nearest_node({0.5, 1});
  for (int i = 0; i < 2; ++i)
    EXPECT_NEAR(c.velocity()[size_t(2 * mid + i)],
                0.5 * (a.velocity()[size_t(2 * left + i)] + a.velocity()[size_t(2 * right + i)]), 1e-14);
  const double at_restart = (tip(a) - tip(d)).norm();
  run(c, 4, 8);
  run(d, 4, 8);
  const double after = (tip(c) - tip(d)).norm();
  EXPECT_GT(tip(d).norm(), 10 * at_restart);
  EXPECT_LT(after, 2 * at_restart) << "restart gap " << at_restart << ", after 5 steps " << after;
  SolidField r(numbered_backwards(cantilever(true)));
  r.initialize(0.03);
  r.load_state(s);
  SolidField a2(cantilever(true));
  a2.initialize(0.03);
  a2.load_state(s);  // the exact path
  run(a2, 4, 8);
  run(r, 4, 8);
  EXPECT_LT((tip(r) - tip(a2)).norm(), 1e-11 * tip(a2).norm()) << tip(r).transpose() << " / " << tip(a2).transpose();
  // A state without its mesh (an older version's) is refused on another mesh, saying so.
  StateFile old;
  for (const char* name : {"t", "nodes", "u", "v", "g"}) old.put(name, s.get(name));
  SolidField e(fine());
  e.initialize(0.03);
  try {
    e.load_state(old);
    FAIL() << "a state without its mesh was moved";
  } catch (const UserError& err) {
    EXPECT_NE(
        std::string(err.what()).find("mesh of 27 nodes, this one has 85, and it has no mesh to move the state from"),
        std::string::npos)
        << err.what();
  }
}

TEST(SolidRestart, ADamagedOrMismatchedStateIsRefusedSayingWhy) {
  // The state of an 8 x 2 cantilever pulled on its right end, moved onto 16 x 4 after each of
  // these changes to it: every one stops with the body, the file and what is wrong.
  SolidField a(cantilever(true));
  a.initialize(0);
  a.set_interface_forces("right", std::vector<double>(2 * a.interface_mesh("right").nodes.size(), 0.1));
  ASSERT_TRUE(a.solve_step(0.01).converged);
  a.accept_step();
  StateFile good;
  a.save_state(good);
  auto refusal = [](const StateFile& s) {
    SolidSetup fine = cantilever(true);
    fine.mesh = make_structured_quad_mesh(rectangle({0, 0}, {4, 1}, 16, 4));
    SolidField f(std::move(fine));
    f.initialize(0.01);
    try {
      f.load_state(s);
    } catch (const UserError& e) {
      return std::string(e.what());
    }
    return std::string("moved");
  };
  EXPECT_EQ(refusal(good), "moved");
  auto changed = [&](const std::string& name, std::vector<double> values) {
    StateFile s = good;
    s.put(name, std::move(values));
    return refusal(s);
  };
  std::vector<double> cells = good.get("mesh.cells");
  cells[5] = 99;
  const std::string out_of_range = changed("mesh.cells", cells);
  EXPECT_NE(out_of_range.find("body 'solid': moving the state of"), std::string::npos) << out_of_range;
  EXPECT_NE(out_of_range.find("is damaged: entry 'mesh.cells' refers to node 99"), std::string::npos) << out_of_range;
  EXPECT_NE(out_of_range.find("NAME.previous.state"), std::string::npos) << out_of_range;
  std::vector<double> odd = good.get("mesh.nodes");
  odd.pop_back();
  EXPECT_NE(changed("mesh.nodes", odd).find("entry 'mesh.nodes' holds 53 values, not a multiple of 2"),
            std::string::npos)
      << changed("mesh.nodes", odd);
  std::vector<double> u = good.get("u");
  u.resize(u.size() - 2);
  EXPECT_NE(changed("u", u).find("entry 'u' holds 52 values for 27 nodes"), std::string::npos) << changed("u", u);
  std::vector<double> facets = good.get("interface.right.facets");
  facets[0] = -1;
  EXPECT_NE(changed("interface.right.facets", facets).find("entry 'interface.right.facets' refers to node -1"),
            std::string::npos)
      << changed("interface.right.facets", facets);
  // The interface load under another boundary name: lost on the new mesh, or put on the wrong end.
  for (const auto& [to, message] : std::vector<std::pair<std::string, std::string>>{
           {"gone", "the state holds the interface forces on boundary 'gone', which this mesh does not have"},
           {"left", "the new boundary node (0, 0) is 4 from the old boundary of that name"}}) {
    StateFile s;
    for (const std::string& name : good.names())
      if (name.rfind("interface.right.", 0) != 0) s.put(name, good.get(name));
    s.put("interface." + to + ".facets", good.get("interface.right.facets"));
    s.put("interface." + to + ".force", good.get("interface.right.force"));
    EXPECT_NE(refusal(s).find(message), std::string::npos) << refusal(s);
  }
}

TEST(StateFile, RoundTripsAndRefusesMissingForeignAndTruncatedFiles) {
  StateFile s;
  s.put("t", 1.25);
  s.put("x", std::vector<double>{1, -2.5, 1e-300, 3});
  s.write(test_temp_path("ok.state"));
  const StateFile r = StateFile::read(test_temp_path("ok.state"));
  EXPECT_EQ(r.scalar("t"), 1.25);
  EXPECT_EQ(r.get("x"), (std::vector<double>{1, -2.5, 1e-300, 3}));
  auto message = [](const std::function<void()>& f) {
    try {
      f();
    } catch (const UserError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message([&] { r.get("y"); }).find("has no entry 'y'"), std::string::npos);
  EXPECT_NE(message([&] { r.scalar("x"); }).find("holds 4 values, expected one"), std::string::npos);
  EXPECT_NE(message([&] { StateFile::read(test_temp_path("none.state")); }).find("not found"), std::string::npos);
  std::ofstream(test_temp_path("foreign.state")) << "key: value\n";
  EXPECT_NE(message([&] { StateFile::read(test_temp_path("foreign.state")); }).find("not an asperity state file"),
            std::string::npos);
  std::filesystem::copy_file(test_temp_path("ok.state"), test_temp_path("cut.state"), std::filesystem::copy_options::overwrite_existing);
  std::filesystem::resize_file(test_temp_path("cut.state"), std::filesystem::file_size(test_temp_path("cut.state")) - 8);
  EXPECT_NE(message([&] { StateFile::read(test_temp_path("cut.state")); }).find("truncated (entry 'x')"), std::string::npos);
}

TEST(StateTransfer, BilinearFieldsAndBoundaryForcesGoOverAndAMissedBodyIsReported) {
  // Two cells; a field bilinear in x and y on the old mesh is reproduced at any point of it.
  QuadMesh old;
  old.nodes = {{0, 0}, {1, 0}, {2, 0}, {0, 1}, {1, 1}, {2, 1}};
  old.cells = {{0, 1, 4, 3}, {1, 2, 5, 4}};
  auto f = [](const Vec2& p) { return 1 + 2 * p.x() - p.y() + 0.5 * p.x() * p.y(); };
  std::vector<double> values;
  for (const Vec2& p : old.nodes) values.push_back(f(p));
  const std::vector<Vec2> points = {{0.3, 0.7}, {1.5, 0.25}, {2, 1}, {1, 0.5}};
  const std::vector<double> at = interpolate_nodal(old, values, 1, points, 0.1);
  for (size_t k = 0; k < points.size(); ++k) EXPECT_NEAR(at[k], f(points[k]), 1e-13) << k;
  // Just outside (a curved boundary meshed twice): the nearest point of the old mesh.
  EXPECT_NEAR(interpolate_nodal(old, values, 1, {{2.01, 0.5}}, 0.1)[0], f({2, 0.5}), 1e-13);
  try {
    interpolate_nodal(old, values, 1, {{3, 0.5}}, 0.1);
    FAIL() << "a node 1 away from the old mesh was given a value";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("is 1 from the old mesh (at most 0.1, half a cell); the new mesh must cover "
                                         "the same body"),
              std::string::npos)
        << e.what();
  }
  // Forces on the segment y = 0 (three nodes) onto five nodes: their sum is kept, and a traction
  // varying linearly along it arrives as that traction's lumped forces.
  BoundaryLoad load;
  load.nodes = {{0, 0}, {1, 0}, {2, 0}};
  load.facets = {{0, 1}, {1, 2}};
  load.force = {{0.5, 0}, {2, 1}, {1.5, 0}};  // traction (1, 0), (2, 1), (3, 0) per length
  const std::vector<Vec2> to = {{0, 0}, {0.5, 0}, {1, 0}, {1.5, 0}, {2, 0}};
  const std::vector<Vec2> moved = transfer_boundary_forces(load, to, {{0, 1}, {1, 2}, {2, 3}, {3, 4}}, 0.1);
  Vec2 sum = Vec2::Zero();
  for (const Vec2& x : moved) sum += x;
  EXPECT_NEAR((sum - Vec2(4, 1)).norm(), 0, 1e-13);
  EXPECT_NEAR((moved[1] - Vec2(0.75, 0.25)).norm(), 0, 1e-13);  // traction (1.5, 0.5) times 0.5
  // A boundary of that name elsewhere (y = 1 instead of 0) takes no load from the old one.
  try {
    transfer_boundary_forces(load, {{0, 1}, {2, 1}}, {{0, 1}}, 0.1);
    FAIL() << "a boundary 1 away from the old one took its forces";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("the new boundary node (0, 1) is 1 from the old boundary of that name"),
              std::string::npos)
        << e.what();
  }
}

namespace {
// Tip displacement at t = 2 of the cantilever swung by a smooth traction on its end (the response
// is in the first bending modes, which every step resolves), with steps of h (uniform) or of
// h, h/2, h/2, h, ... (a step halved and doubled back, as coupling cut-backs do).
Eigen::Vector2d swing(double h, bool bdf2, double theta, bool uneven, int cut = 0) {
  SolidSetup s = cantilever(true, bdf2);
  s.theta = theta;
  LoadCondition push;
  push.boundary = "right";
  push.value = {Expression::constant(0), Expression::parse("-0.5*sin(1.5*t)^2", {"x", "y", "t"})};
  s.loads = {push};
  SolidField f(std::move(s));
  f.initialize(0);
  double t = 0;
  for (int k = 0; t < 2 - 1e-12; ++k) {
    // cut > 0: blocks of four steps h / cut, then four of h (the step ratio cut after each block)
    const double dt = cut ? (k % 8 < 4 ? h / cut : h) : uneven && k % 3 ? h / 2 : h;
    t = std::min(2.0, t + dt);
    EXPECT_TRUE(f.solve_step(t).converged);
    f.accept_step();
  }
  return tip(f);
}

double observed_order(bool bdf2, double theta, bool uneven) {
  const Eigen::Vector2d a = swing(0.05, bdf2, theta, uneven), b = swing(0.025, bdf2, theta, uneven),
                        c = swing(0.0125, bdf2, theta, uneven);
  return std::log2((a - b).norm() / (b - c).norm());
}
}  // namespace

TEST(SolidTime, Bdf2ConvergesAtSecondOrderAlsoWhenTheStepChanges) {
  // Self-convergence of the tip at t = 2 under step halving (steps from 1/60 of the first
  // bending period down). Backward Euler shows that the measure tells first from second order.
  // (measured 2.03 and 2.16; the trapezoidal rule 2.00 and 1.84; backward Euler 0.93)
  EXPECT_NEAR(observed_order(true, 1, false), 2.0, 0.1);
  EXPECT_NEAR(observed_order(true, 1, true), 2.0, 0.25);     // the step ratios 1/2 and 2 move it
  EXPECT_NEAR(observed_order(false, 0.5, true), 2.0, 0.25);  // the trapezoidal rule
  EXPECT_NEAR(observed_order(false, 1.0, false), 1.0, 0.1);  // backward Euler
}

TEST(SolidTime, Bdf2StaysStableWhenTheStepGrowsAfterCutBacks) {
  // A coupled run returns to the full step right after its cut-backs (the step ratio 2^k, where
  // BDF2's parasitic root is 2^(k-1) or so). The step before was as much shorter, whose root is as
  // much smaller: repeated drops to h / 8 and jumps back stay near the uniform-step answer
  // (measured 0.14 %; with backward Euler for the jumps, 1.5 %).
  const Eigen::Vector2d fine = swing(0.0125, true, 1, false), jumps = swing(0.05, true, 1, false, 8);
  EXPECT_LT((jumps - fine).norm(), 3e-3 * fine.norm());
}

TEST(SolidTime, Bdf2DampsTheModesAStepCannotResolveTheTrapezoidalRuleKeepsThem) {
  // A stiff cantilever kicked into motion with steps far longer than its highest periods: the
  // part of the velocity that flips sign from step to step (its second difference) is what a
  // coupled fluid sees as force noise. The trapezoidal rule keeps it; BDF2 removes it, while the
  // resolved first bending mode (omega dt ~ 0.06) hardly notices either.
  auto flip = [](bool bdf2, double dt) {
    SolidSetup s = cantilever(true, bdf2);
    s.material = make_neo_hookean({1e4, 0.3});
    s.initial_velocity = {Expression::constant(0), Expression::parse("0.01*x", {"x", "y"})};
    SolidField f(std::move(s));
    f.initialize(0);
    std::vector<std::vector<double>> v;
    for (int k = 1; k <= 80; ++k) {
      EXPECT_TRUE(f.solve_step(dt * k).converged);
      f.accept_step();
      v.emplace_back(f.velocity().begin(), f.velocity().end());
    }
    auto second_difference = [&](size_t k) {
      double s2 = 0;
      for (size_t i = 0; i < v[k].size(); ++i) s2 += std::pow(v[k + 1][i] - 2 * v[k][i] + v[k - 1][i], 2);
      return std::sqrt(s2) / 4;
    };
    return std::pair{second_difference(1), second_difference(78)};
  };
  const auto [trap_start, trap_end] = flip(false, 0.01);
  const auto [bdf_start, bdf_end] = flip(true, 0.01);
  EXPECT_GT(trap_end, 0.5 * trap_start) << trap_start << " -> " << trap_end;
  // (measured over 80 steps: the trapezoidal rule keeps 91 %, BDF2 ends 62 x below it, near the
  // second difference of the resolved motion itself)
  EXPECT_LT(bdf_end, 0.05 * trap_end) << bdf_start << " -> " << bdf_end;
}

TEST(SolidRestart, ABdf2StateMovesWithItsStepBefore) {
  // BDF2 needs the step before the accepted one: the state file holds it, and moving the state
  // onto another numbering of the mesh (the moving path) must go on exactly as the same mesh
  // does. Without it the first step after the restart is backward Euler, and the run differs.
  auto setup = [] {
    SolidSetup s = cantilever(true, true);
    s.initial_velocity = {Expression::constant(0), Expression::parse("0.1*x", {"x", "y"})};
    return s;
  };
  auto run = [](SolidField& f, int from, int to) {
    for (int k = from; k <= to; ++k) {
      ASSERT_TRUE(f.solve_step(0.01 * k).converged);
      f.accept_step();
    }
  };
  SolidField a(setup());
  a.initialize(0);
  run(a, 1, 3);
  StateFile s;
  a.save_state(s);
  ASSERT_TRUE(s.has("u.before"));
  run(a, 4, 8);
  SolidField same(setup()), moved(numbered_backwards(setup())), forgetful(setup());
  StateFile without;
  for (const char* name : {"t", "nodes", "u", "v", "g"}) without.put(name, s.get(name));
  for (auto [f, state] : {std::pair{&same, &s}, std::pair{&moved, &s}, std::pair{&forgetful, &without}}) {
    f->initialize(0.03);
    f->load_state(*state);
    run(*f, 4, 8);
  }
  for (size_t i = 0; i < a.displacement().size(); ++i) EXPECT_DOUBLE_EQ(same.displacement()[i], a.displacement()[i]);
  EXPECT_LT((tip(moved) - tip(a)).norm(), 1e-11 * tip(a).norm());
  EXPECT_GT((tip(forgetful) - tip(a)).norm(), 1e-6 * tip(a).norm());
}

// The compliance the broker's interface Newton uses is d(interface displacement)/d(interface
// force) at the converged state: against central differences of re-solved steps, static (a large
// load, so the tangent is not the initial one) and dynamic (the tangent carries the mass).
TEST(SolidCompliance, MatchesFiniteDifferencesOfTheInterfaceResponse) {
  for (bool dynamic : {false, true}) {
    SolidField f(cantilever(dynamic));
    f.initialize(0);
    const size_t n = 2 * f.interface_mesh("right").nodes.size();
    std::vector<double> load(n);
    for (size_t k = 0; k < n; ++k) load[k] = k % 2 ? -3.0 : 1.0;
    const double t1 = dynamic ? 0.05 : 1.0;
    const SolidField::Checkpoint start = f.checkpoint();
    auto response = [&](const std::vector<double>& forces) {
      f.restore(start);
      f.set_interface_forces("right", forces);
      EXPECT_TRUE(f.solve_step(t1).converged);
      return f.interface_positions("right");
    };
    const std::vector<double> x0 = response(load);
    const std::vector<double> C = f.interface_compliance("right");
    ASSERT_EQ(C.size(), n * n);
    const auto [largest, worst] = check_compliance(C, load, 1e-4, response);
    EXPECT_GT(largest, 1e-3) << "dynamic " << dynamic;
    EXPECT_LT(worst, 1e-6 * largest) << "dynamic " << dynamic;
    // Symmetric (a hyperelastic tangent), and the body moves with the load: x0 is not the mesh.
    for (size_t r = 0; r < n; ++r)
      for (size_t c = 0; c < n; ++c) EXPECT_NEAR(C[r * n + c], C[c * n + r], 1e-9 * largest);
    const int first = f.mesh().boundary_nodes("right")[0];
    EXPECT_GT(std::abs(x0[1] - f.mesh().nodes[size_t(first)].y()), 1e-2);
  }
}
