// The solid field's coupling interface: interface meshes, nodal force input, positions and
// velocities, checkpoint/restore, restart files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include "fem/structured_mesh.hpp"
#include "solid_solver/solid_field.hpp"

using namespace asperity;
using namespace asperity::solid;

namespace {
SolidSetup cantilever(bool dynamic) {
  SolidSetup s;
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
    double len = (b.mesh().nodes[size_t(im.nodes[size_t(s[0])])] -
                  b.mesh().nodes[size_t(im.nodes[size_t(s[1])])]).norm();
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
  SolidSetup s = cantilever(true);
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

TEST(SolidRestart, AStateFileResumesTheRunExactlyAndOnlyOnItsMesh) {
  auto run = [](SolidField& f, int from, int to) {
    for (int k = from; k <= to; ++k) {
      std::vector<double> forces(2 * f.interface_mesh("right").nodes.size(), 0.2 * k);
      f.set_interface_forces("right", forces);
      ASSERT_TRUE(f.solve_step(0.01 * k).converged);
      f.accept_step();
    }
  };
  SolidField a(cantilever(true)), b(cantilever(true));
  a.initialize(0);
  run(a, 1, 3);
  StateFile s;
  a.save_state(s);
  const std::string path = ::testing::TempDir() + "/solid_restart.state";
  s.write(path);
  run(a, 4, 6);
  b.initialize(0.03);
  b.load_state(StateFile::read(path));
  EXPECT_DOUBLE_EQ(b.time(), 0.03);
  run(b, 4, 6);
  for (size_t i = 0; i < a.displacement().size(); ++i) EXPECT_DOUBLE_EQ(a.displacement()[i], b.displacement()[i]);
  for (size_t i = 0; i < a.velocity().size(); ++i) EXPECT_DOUBLE_EQ(a.velocity()[i], b.velocity()[i]);
  SolidSetup other = cantilever(true);
  other.mesh = make_structured_quad_mesh(rectangle({0, 0}, {4, 1}, 16, 4));
  SolidField c(std::move(other));
  c.initialize(0.03);
  try {
    c.load_state(StateFile::read(path));
    FAIL() << "a state of another mesh was accepted";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("mesh of 27 nodes, this one has 85"), std::string::npos) << e.what();
  }
}

TEST(StateFile, RoundTripsAndRefusesMissingForeignAndTruncatedFiles) {
  const std::string dir = ::testing::TempDir();
  StateFile s;
  s.put("t", 1.25);
  s.put("x", std::vector<double>{1, -2.5, 1e-300, 3});
  s.write(dir + "/ok.state");
  const StateFile r = StateFile::read(dir + "/ok.state");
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
  EXPECT_NE(message([&] { StateFile::read(dir + "/none.state"); }).find("not found"), std::string::npos);
  std::ofstream(dir + "/foreign.state") << "key: value\n";
  EXPECT_NE(message([&] { StateFile::read(dir + "/foreign.state"); }).find("not an asperity state file"),
            std::string::npos);
  std::filesystem::copy_file(dir + "/ok.state", dir + "/cut.state", std::filesystem::copy_options::overwrite_existing);
  std::filesystem::resize_file(dir + "/cut.state", std::filesystem::file_size(dir + "/cut.state") - 8);
  EXPECT_NE(message([&] { StateFile::read(dir + "/cut.state"); }).find("truncated (entry 'x')"), std::string::npos);
}
