// The poro field: the assembled Jacobian against central differences of the residual (every
// volume and facet term, inertia, theta < 1, contact flags), and basic consistency checks.
#include <gtest/gtest.h>

#include <petscmat.h>

#include <random>

#include "compliance_check.hpp"
#include "fem/structured_mesh.hpp"
#include "poro_solver/poro_field.hpp"

using namespace asperity;
using namespace asperity::poro;

namespace {
PoroMaterial layer_material(bool kozeny_carman) {
  PoroMaterial m;
  m.E = 0.25e6;
  m.nu = 0.2;
  m.c_tilde = 0.25e6;
  m.alpha = 3;
  m.kappa = 0.8e6;
  m.eta = 1e3;
  m.phi0 = 0.5;
  m.K0 = 4.6e-10;
  m.kozeny_carman = kozeny_carman;
  m.viscosity = 1e-3;
  m.fluid_density = 1000;
  m.solid_density = 1200;
  return m;
}

PoroSetup small_layer(bool inertia, bool steady) {
  PoroSetup s;
  s.mesh = make_structured_quad_mesh(rectangle({0, 0}, {1e-3, 2e-4}, 3, 2));
  s.material = layer_material(true);
  s.inertia = inertia;
  s.steady = steady;
  s.theta = 0.6;
  DirichletCondition fix;
  fix.boundary = "bottom";
  fix.value = {Expression::constant(0), Expression::constant(0)};
  s.skeleton_dirichlet = {fix};
  DirichletCondition wall;
  wall.boundary = "bottom";
  wall.components = DirichletCondition::Components::normal;
  wall.value = {Expression::constant(0), Expression::constant(0)};
  s.fluid_dirichlet = {wall};
  PressureCondition in;
  in.boundary = "left";
  in.value = Expression::parse("1e4*(1 + y/2e-4)", {"x", "y", "t"});
  s.pressures = {in};
  s.no_outflow = {"top"};
  LoadCondition load;
  load.boundary = "top";
  load.value = {Expression::constant(1e3), Expression::constant(-2e4)};
  s.loads = {load};
  return s;
}

std::vector<double> residual_copy(PoroField& f) {
  f.assemble(false);
  auto r = f.residual();
  return {r.begin(), r.end()};
}

// Max relative difference between the Jacobian and central differences, over all columns.
double jacobian_error(PoroField& f, unsigned seed) {
  const int n = f.n_free_dofs();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<double> delta(static_cast<size_t>(n));
  for (double& d : delta) d = 0.05 * U(rng);
  f.update(delta, 1.0);  // a generic state (scaled unknowns are O(1) per field)
  f.assemble(true);
  Mat A = f.jacobian();
  double worst = 0, scale = 0;
  std::vector<double> e(size_t(n), 0.0);
  std::vector<PetscInt> rows(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) rows[size_t(i)] = i;
  for (int j = 0; j < n; ++j) {
    const double h = 1e-6;
    e.assign(size_t(n), 0.0);
    e[size_t(j)] = h;
    f.update(e, 1.0);
    std::vector<double> rp = residual_copy(f);
    f.update(e, -2.0);
    std::vector<double> rm = residual_copy(f);
    f.update(e, 1.0);
    std::vector<PetscScalar> col(static_cast<size_t>(n));
    PetscInt cj = j;
    MatGetValues(A, n, rows.data(), 1, &cj, col.data());
    for (int i = 0; i < n; ++i) {
      double fd = (rp[size_t(i)] - rm[size_t(i)]) / (2 * h);
      worst = std::max(worst, std::abs(fd - col[size_t(i)]));
      scale = std::max(scale, std::abs(col[size_t(i)]));
    }
  }
  std::printf("jacobian error %.3e (scale %.3e, %d unknowns)\n", worst / scale, scale, n);
  return worst / scale;
}
}  // namespace

TEST(PoroTangent, MatchesFiniteDifferencesQuasiStatic) {
  PoroField f(small_layer(false, false));
  f.initialize(0);
  f.begin_step(0.1);
  EXPECT_LT(jacobian_error(f, 1), 1e-6);
}

TEST(PoroTangent, MatchesFiniteDifferencesWithInertiaAndContactFlags) {
  PoroField f(small_layer(true, false));
  f.initialize(0);
  f.begin_step(0.1);
  std::vector<double> flags = {0, 1, 1, 0.5};  // left to right along the top
  f.set_contact_flags("top", flags);
  EXPECT_LT(jacobian_error(f, 2), 1e-6);
}

// The Robin part of a coupled pore-pressure condition (robin_resistance on an fpi boundary), on
// the drained right end and on the top under partial contact flags.
TEST(PoroTangent, MatchesFiniteDifferencesWithARobinPressureCondition) {
  PoroSetup s = small_layer(false, false);
  s.no_outflow.clear();
  s.fluid_robin = {{"right", 3e9}, {"top", 1e9}};
  PoroField f(s);
  f.initialize(0);
  f.begin_step(0.1);
  f.set_contact_flags("top", std::vector<double>{0, 1, 0.5, 0});
  EXPECT_LT(jacobian_error(f, 4), 1e-6);
}

TEST(PoroTangent, MatchesFiniteDifferencesSteady) {
  PoroField f(small_layer(false, true));
  f.initialize(0);
  f.begin_step(1);
  EXPECT_LT(jacobian_error(f, 3), 1e-6);
}

TEST(PoroField, InitialStateIsAtRestWithTheInitialPorosity) {
  PoroSetup s = small_layer(false, false);
  s.loads.clear();
  s.pressures.clear();
  PoroField f(std::move(s));
  f.initialize(0);
  f.begin_step(0.1);
  f.assemble(false);
  double r = 0;
  for (double v : f.residual()) r = std::max(r, std::abs(v));
  EXPECT_LT(r, 1e-14);
  auto pr = f.projected();
  for (double phi : pr.porosity) EXPECT_NEAR(phi, 0.5, 1e-14);
}

namespace {
// A laterally confined layer squeezed from the top (solvable steps, unlike the generic state of
// the tangent tests).
PoroSetup squeezed_layer() {
  PoroSetup s = small_layer(false, false);
  s.material.alpha = 8;  // even: the c~ term stiffens in compression too
  s.loads[0].value = {Expression::constant(0), Expression::constant(-2e4)};
  DirichletCondition roller;
  roller.components = DirichletCondition::Components::x;
  roller.value = {Expression::constant(0), Expression::constant(0)};
  for (const char* b : {"left", "right"}) {
    roller.boundary = b;
    s.skeleton_dirichlet.push_back(roller);
  }
  return s;
}
}  // namespace

TEST(PoroCoupling, ContactFlagsActLikeTheNoOutflowCondition) {
  // The same squeezed layer twice: no_outflow on the top as a condition, or as contact flags.
  auto run = [](bool flags) {
    PoroSetup s = squeezed_layer();
    if (flags) s.no_outflow.clear();
    PoroField f(std::move(s));
    f.initialize(0);
    if (flags) f.set_contact_flags("top", std::vector<double>(4, 1.0));
    for (int k = 1; k <= 3; ++k) {
      NewtonReport rep = f.solve_step(0.1 * k);
      EXPECT_TRUE(rep.converged) << rep.failure << "\n" << rep.history();
      f.accept_step();
    }
    std::vector<double> out;
    for (int n = 0; n < f.mesh().n_nodes(); ++n) {
      out.push_back(f.nodal_pressure(n));
      out.push_back(f.nodal_fluid_velocity(n).y());
    }
    return out;
  };
  std::vector<double> a = run(false), b = run(true);
  double scale = 0;
  for (double v : a) scale = std::max(scale, std::abs(v));
  for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-12 * scale);
}

TEST(PoroCoupling, InterfaceForcesOnTheSkeletonActLikeTheEquivalentTraction) {
  auto make = [](bool as_forces) {
    PoroSetup s = squeezed_layer();
    if (as_forces) s.loads.clear();
    return s;
  };
  PoroField a(make(false)), b(make(true));
  a.initialize(0);
  b.initialize(0);
  // The traction (0, -2e4) on the top (length 1e-3, 3 segments) as consistent nodal forces.
  InterfaceMesh im = b.interface_mesh("top");
  std::vector<double> forces(2 * im.nodes.size(), 0.0);
  for (const auto& s : im.segments) {
    double len =
        (b.mesh().nodes[size_t(im.nodes[size_t(s[0])])] - b.mesh().nodes[size_t(im.nodes[size_t(s[1])])]).norm();
    for (int end : s) {
      forces[size_t(2 * end + 1)] += -2e4 * len / 2;
    }
  }
  b.set_interface_forces("top", "contact", PoroField::Phase::skeleton, forces);
  ASSERT_TRUE(a.solve_step(0.1).converged);
  ASSERT_TRUE(b.solve_step(0.1).converged);
  for (int n = 0; n < a.mesh().n_nodes(); ++n) {
    EXPECT_NEAR(a.nodal_displacement(n).y(), b.nodal_displacement(n).y(), 1e-12);
    EXPECT_NEAR(a.nodal_pressure(n), b.nodal_pressure(n), 1e-6);
  }
  EXPECT_THROW(b.set_contact_flags("top", std::vector<double>(3, 1.0)), UserError);
  EXPECT_THROW(b.set_interface_forces("top", "x", PoroField::Phase::fluid, std::vector<double>(3, 0.0)), UserError);
}

// Restart states: a layer saved after a step and loaded into a fresh field continues exactly as
// the field that never stopped; a state of another mesh is refused, saying so.
TEST(PoroRestart, StateRoundTripContinuesExactlyAndAnotherMeshIsRefused) {
  PoroField a(squeezed_layer());
  a.initialize(0);
  ASSERT_TRUE(a.solve_step(0.1).converged);
  a.accept_step();
  StateFile s;
  a.save_state(s);
  PoroField b(squeezed_layer());
  b.initialize(0);
  b.load_state(s);
  EXPECT_DOUBLE_EQ(b.time(), 0.1);
  ASSERT_TRUE(a.solve_step(0.2).converged);
  ASSERT_TRUE(b.solve_step(0.2).converged);
  for (int n = 0; n < a.mesh().n_nodes(); ++n) {
    EXPECT_EQ(a.nodal_pressure(n), b.nodal_pressure(n));
    EXPECT_EQ(a.nodal_displacement(n), b.nodal_displacement(n));
  }
  PoroSetup finer = squeezed_layer();
  finer.mesh = make_structured_quad_mesh(rectangle({0, 0}, {1e-3, 1e-4}, 6, 2));
  PoroField c(std::move(finer));
  c.initialize(0);
  try {
    c.load_state(s);
    FAIL() << "a state of another mesh was accepted";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("restarts on the mesh it stopped on"), std::string::npos) << e.what();
  }
}

// The layer's compliance for the contact broker's interface Newton: d(skeleton displacement of
// the top)/d(nodal skeleton force there) at the converged step, against central differences of
// re-solved steps (the pore fluid answering within the step).
TEST(PoroCoupling, ComplianceMatchesFiniteDifferencesOfTheInterfaceResponse) {
  PoroField f(squeezed_layer());
  f.initialize(0);
  const std::vector<int> top = f.mesh().boundary_nodes("top");
  const size_t n = 2 * top.size();
  std::vector<double> load(n);
  for (size_t k = 0; k < n; ++k) load[k] = k % 2 ? -3.0 : 0.5;
  const PoroField::Checkpoint start = f.checkpoint();
  auto response = [&](const std::vector<double>& forces) {
    f.restore(start);
    f.set_interface_forces("top", "contact", PoroField::Phase::skeleton, forces);
    EXPECT_TRUE(f.solve_step(0.1).converged);
    std::vector<double> u;
    for (int node : top) u.insert(u.end(), {f.nodal_displacement(node).x(), f.nodal_displacement(node).y()});
    return u;
  };
  response(load);
  const std::vector<double> C = f.interface_compliance("top");
  ASSERT_EQ(C.size(), n * n);
  const auto [largest, worst] = check_compliance(C, load, 1e-3, response);
  EXPECT_GT(largest, 0);
  EXPECT_LT(worst, 1e-6 * largest) << "largest " << largest;
  // The rollers hold the corners in x: those rows and columns vanish.
  EXPECT_EQ(C[0], 0.0);
}
