// Finite-difference checks of every analytic derivative of the solid: material stress against
// the energy, material tangents against the stress (3D, plane strain, plane stress), element
// residuals against the element energy, element tangents against residuals (Q1 and F-bar), and
// the assembled Jacobian of the whole field (static and dynamic, with constraints).
#include <gtest/gtest.h>

#include "fem/q1.hpp"
#include "fem/structured_mesh.hpp"
#include "solid_solver/kernels.hpp"
#include "solid_solver/solid_field.hpp"

using namespace asperity;
using namespace asperity::solid;

namespace {

struct MaterialCase {
  const char* name;
  const char* model;
  double nu;
  double amplitude;  // of the sample element displacement (J^(-2 beta) explodes for nu -> 1/2)
  // Relative FD tolerance of element tangents. For nu = 0.4999 (beta = 2500) the rounding of J
  // is amplified 5000-fold by J^(-2 beta), which sets a noise floor near 5e-7 at h = 1e-6.
  double element_tol;
};
const MaterialCase kMaterials[] = {{"neo_hookean", "neo_hookean", 0.3, 1.0, 1e-7},
                                   {"neo_hookean_nu0", "neo_hookean", 0.0, 1.0, 1e-7},
                                   {"neo_hookean_nearly_incompressible", "neo_hookean", 0.4999, 0.01, 2e-6},
                                   {"saint_venant_kirchhoff", "saint_venant_kirchhoff", 0.3, 1.0, 1e-7}};

Mat3 sample_F3() {
  Mat3 F;
  F << 1.10, 0.12, -0.05, -0.08, 0.93, 0.04, 0.03, -0.06, 1.02;
  return F;
}
Mat2 sample_F2() {
  Mat2 F;
  F << 1.08, 0.15, -0.11, 0.95;
  return F;
}

}  // namespace

class MaterialFD : public testing::TestWithParam<MaterialCase> {};

TEST_P(MaterialFD, StressIsEnergyDerivativeAndTangentIsStressDerivative) {
  auto m = make_material(GetParam().model, {2.0, GetParam().nu});
  const Mat3 F = sample_F3();
  Response3 r, rp, rm;
  m->evaluate(F - Mat3::Identity(), true, r);
  const double h = 1e-6;
  double scale = r.A.cwiseAbs().maxCoeff();
  for (int k = 0; k < 3; ++k)
    for (int L = 0; L < 3; ++L) {
      Mat3 Fp = F, Fm = F;
      Fp(k, L) += h;
      Fm(k, L) -= h;
      m->evaluate(Fp - Mat3::Identity(), false, rp);
      m->evaluate(Fm - Mat3::Identity(), false, rm);
      EXPECT_NEAR((rp.psi - rm.psi) / (2 * h), r.P(k, L), 1e-6 * scale);
      for (int i = 0; i < 3; ++i)
        for (int J = 0; J < 3; ++J)
          EXPECT_NEAR((rp.P(i, J) - rm.P(i, J)) / (2 * h), r.A(3 * i + J, 3 * k + L), 1e-6 * scale)
              << GetParam().name << " dP" << i << J << "/dF" << k << L;
    }
}

TEST_P(MaterialFD, PlaneModelsTangents) {
  std::shared_ptr<const Material> m = make_material(GetParam().model, {2.0, GetParam().nu});
  for (bool stress : {false, true}) {
    auto model = stress ? make_plane_stress(m) : make_plane_strain(m);
    const Mat2 F = sample_F2();
    Response2 r, rp, rm;
    model->evaluate(F - Mat2::Identity(), true, r);
    if (stress) {
      Response3 r3;
      Mat3 F3 = Mat3::Zero();
      F3.topLeftCorner<2, 2>() = F;
      F3(2, 2) = r.F33;
      m->evaluate(F3 - Mat3::Identity(), false, r3);
      EXPECT_NEAR(r3.P(2, 2), 0.0, 1e-10) << "plane stress condition";
    }
    const double h = 1e-6;
    double scale = r.A.cwiseAbs().maxCoeff();
    for (int k = 0; k < 2; ++k)
      for (int L = 0; L < 2; ++L) {
        Mat2 Fp = F, Fm = F;
        Fp(k, L) += h;
        Fm(k, L) -= h;
        model->evaluate(Fp - Mat2::Identity(), false, rp);
        model->evaluate(Fm - Mat2::Identity(), false, rm);
        EXPECT_NEAR((rp.psi - rm.psi) / (2 * h), r.P(k, L), 1e-6 * scale);
        for (int i = 0; i < 2; ++i)
          for (int J = 0; J < 2; ++J)
            EXPECT_NEAR((rp.P(i, J) - rm.P(i, J)) / (2 * h), r.A(2 * i + J, 2 * k + L), 2e-6 * scale)
                << GetParam().name << (stress ? " plane stress" : " plane strain");
      }
  }
}

INSTANTIATE_TEST_SUITE_P(Laws, MaterialFD, testing::ValuesIn(kMaterials),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(MaterialLimits, NeoHookeanLinearisesToHooke) {
  // Small strain: P ~ lambda tr(eps) I + 2 mu eps.
  ElasticConstants k{3.0, 0.25};
  auto m = make_neo_hookean(k);
  Mat3 H;
  H << 1e-7, 2e-7, 0, 0, -3e-7, 0, 0, 0, 0.5e-7;
  Mat3 eps = 0.5 * (H + H.transpose());
  Response3 r;
  m->evaluate(H, false, r);
  Mat3 hooke = k.lambda() * eps.trace() * Mat3::Identity() + 2 * k.mu() * eps;
  EXPECT_NEAR((r.P - hooke).norm(), 0.0, 1e-12);
}

TEST(MaterialLimits, TinyStrainsKeepTheirDigits) {
  // At a strain of 1e-10 the stress is Hooke's to ~1e-10 relative. Formed from F, C - I or
  // F - F^-T it kept 6 digits (the Newton residual floor of the FSI3 flag's start-up).
  Mat3 H0;
  H0 << 1.3e-10, 2.1e-10, 0, -0.7e-10, -3.2e-10, 0, 0, 0, 0.9e-10;
  for (const MaterialCase& mc : kMaterials) {
    // J^(-2 beta) of the nearly incompressible law is nonlinear at 2 beta ln J ~ 5e-7 already:
    // a thousand times smaller strain for it
    const Mat3 H = mc.nu > 0.49 ? Mat3(1e-3 * H0) : H0;
    const Mat3 eps = 0.5 * (H + H.transpose());
    ElasticConstants k{5.6e6, mc.nu};
    std::shared_ptr<const Material> m = make_material(mc.model, k);
    Response3 r;
    m->evaluate(H, false, r);
    const Mat3 hooke = k.lambda() * eps.trace() * Mat3::Identity() + 2 * k.mu() * eps;
    EXPECT_LT((r.P - hooke).norm(), 1e-8 * hooke.norm()) << mc.name;
    // plane stress: sigma = E / (1 - nu^2) ((1 - nu) eps + nu tr(eps) I), with the thickness
    // strain found to the same digits
    auto model = make_plane_stress(m);
    const Mat2 H2 = H.topLeftCorner<2, 2>(), eps2 = eps.topLeftCorner<2, 2>();
    Response2 r2;
    model->evaluate(H2, false, r2);
    const Mat2 plane = k.E / (1 - mc.nu * mc.nu) * ((1 - mc.nu) * eps2 + mc.nu * eps2.trace() * Mat2::Identity());
    EXPECT_LT((r2.P - plane).norm(), 1e-8 * plane.norm()) << mc.name << " plane stress";
  }
}

namespace {

kernels::Nodal sample_displacement() {
  kernels::Nodal U;
  U << 0.01, 0.08, -0.03, 0.05, 0.02, -0.04, 0.06, 0.01;
  return U;
}

// Energy, residual and tangent of one element (2x2 Gauss) for the given formulation.
struct ElementEval {
  bool fbar;
  std::unique_ptr<PlaneModel> model;
  CellValues<2> cv{gauss<2>(2)};
  CellValues<2> centre;
  CellValues<2>::Coords X;

  static QuadratureRule<2> centre_rule() {
    QuadratureRule<2> q;
    q.points = {Eigen::Vector2d::Zero()};
    q.weights = {4.0};
    return q;
  }
  ElementEval(bool f, std::unique_ptr<PlaneModel> m) : fbar(f), model(std::move(m)), centre(centre_rule()) {
    X << 0.0, 1.2, 1.1, -0.1, 0.0, 0.1, 0.9, 1.0;
    cv.reinit(X, 0);
    centre.reinit(X, 0);
  }
  double energy(const kernels::Nodal& U, kernels::LocalVec* R, kernels::LocalMat* K) {
    double psi = 0;
    if (R) R->setZero();
    if (K) K->setZero();
    Mat2 F0 = kernels::deformation_gradient(U, centre.dN(0));
    for (int q = 0; q < cv.n_points(); ++q) {
      Mat2 F = kernels::deformation_gradient(U, cv.dN(q));
      Response2 r;
      kernels::LocalVec Rq = kernels::LocalVec::Zero();
      if (fbar) {
        double s = std::sqrt(F0.determinant() / F.determinant());
        model->evaluate(s * F - Mat2::Identity(), K != nullptr, r);
        kernels::fbar_internal_force(cv.dN(q), centre.dN(0), F, F0, s, r, cv.JxW(q), Rq, K);
      } else {
        model->evaluate(F - Mat2::Identity(), K != nullptr, r);
        kernels::internal_force(cv.dN(q), r, cv.JxW(q), Rq, K);
      }
      if (R) *R += Rq;
      psi += r.psi * cv.JxW(q);
    }
    return psi;
  }
};

}  // namespace

class ElementFD : public testing::TestWithParam<std::tuple<MaterialCase, bool, bool>> {};

TEST_P(ElementFD, ResidualIsEnergyGradientAndTangentIsResidualDerivative) {
  auto [mc, plane_stress, fbar] = GetParam();
  std::shared_ptr<const Material> m = make_material(mc.model, {2.0, mc.nu});
  ElementEval e(fbar, plane_stress ? make_plane_stress(m) : make_plane_strain(m));
  const kernels::Nodal U = mc.amplitude * sample_displacement();
  kernels::LocalVec R, Rp, Rm;
  kernels::LocalMat K;
  e.energy(U, &R, &K);
  // Fourth-order central differences: the nearly incompressible law is stiff enough that the
  // second-order stencil's truncation error would hide a wrong tangent entry or flag a right one.
  const double h = 1e-6;
  double scale = K.cwiseAbs().maxCoeff();
  auto perturbed = [&](int b, int k, double d, kernels::LocalVec& Rd) {
    kernels::Nodal Ud = U;
    Ud(k, b) += d;
    return e.energy(Ud, &Rd, nullptr);
  };
  kernels::LocalVec Rp2, Rm2;
  for (int b = 0; b < 4; ++b)
    for (int k = 0; k < 2; ++k) {
      double ep = perturbed(b, k, h, Rp), em = perturbed(b, k, -h, Rm);
      double ep2 = perturbed(b, k, 2 * h, Rp2), em2 = perturbed(b, k, -2 * h, Rm2);
      EXPECT_NEAR((8 * (ep - em) - (ep2 - em2)) / (12 * h), R[2 * b + k], mc.element_tol * scale);
      for (int i = 0; i < 8; ++i)
        EXPECT_NEAR((8 * (Rp[i] - Rm[i]) - (Rp2[i] - Rm2[i])) / (12 * h), K(i, 2 * b + k), mc.element_tol * scale)
            << mc.name << (fbar ? " fbar" : " q1") << " K(" << i << "," << 2 * b + k << ")";
    }
}

INSTANTIATE_TEST_SUITE_P(Q1, ElementFD,
                         testing::Combine(testing::ValuesIn(kMaterials), testing::Bool(), testing::Values(false)),
                         [](const auto& info) {
                           return std::string(std::get<0>(info.param).name) +
                                  (std::get<1>(info.param) ? "_plane_stress" : "_plane_strain");
                         });
INSTANTIATE_TEST_SUITE_P(Fbar, ElementFD,
                         testing::Combine(testing::ValuesIn(kMaterials), testing::Values(false), testing::Values(true)),
                         [](const auto& info) {
                           return std::string(std::get<0>(info.param).name) +
                                  (std::get<1>(info.param) ? "_plane_stress" : "_plane_strain") +
                                  (std::get<2>(info.param) ? "_fbar" : "_q1");
                         });

// The assembled Jacobian of the whole field (free unknowns, constraints, inertia, loads) against
// central differences of the assembled residual: static, one-step-theta, and BDF2 in a step
// half as long as the one before (all three BDF2 coefficients in play).
enum class TimeMode { static_, theta, bdf2 };
class FieldJacobianFD : public testing::TestWithParam<std::tuple<TimeMode, bool>> {};

TEST_P(FieldJacobianFD, AssembledJacobianMatchesResidualDifferences) {
  auto [mode, fbar] = GetParam();
  const bool dynamic = mode != TimeMode::static_;
  SolidSetup s;
  // Slanted bottom: its normal constraint mixes the x and y components (the general T path).
  StructuredQuadSpec spec;
  spec.corners = {Eigen::Vector2d(0, 0), Eigen::Vector2d(2, 0.5), Eigen::Vector2d(2, 1.5), Eigen::Vector2d(0, 1)};
  spec.nx = 3;
  spec.ny = 2;
  s.mesh = make_structured_quad_mesh(spec);
  s.material = make_neo_hookean({5.0, 0.35});
  s.density = 2.0;
  s.dynamic = dynamic;
  s.theta = 0.6;
  s.bdf2 = mode == TimeMode::bdf2;
  s.fbar = fbar;
  DirichletCondition left;
  left.boundary = "left";
  left.value = {Expression::constant(0), Expression::parse("0.05*t", {"x", "y", "t"})};
  DirichletCondition roller;
  roller.boundary = "bottom";
  roller.components = DirichletCondition::Components::normal;
  roller.value = {Expression::constant(0.01), Expression::constant(0)};
  s.dirichlet = {left, roller};
  LoadCondition pull;
  pull.boundary = "right";
  pull.value = {Expression::constant(0.4), Expression::parse("0.2*y", {"x", "y", "t"})};
  s.loads = {pull};
  s.body_force = VectorExpression{Expression::constant(0.1), Expression::constant(-0.2)};
  s.initial_velocity = {Expression::parse("0.1*x", {"x", "y"}), Expression::constant(0)};
  s.initial_displacement = {Expression::parse("0.02*x*y", {"x", "y"}), Expression::constant(0)};
  SolidField f(std::move(s));
  f.initialize(0.0);
  if (mode == TimeMode::bdf2) {
    for (double t : {0.1, 0.2}) {
      ASSERT_TRUE(f.solve_step(t).converged);
      f.accept_step();
    }
    f.solve_step(0.25);
  } else {
    f.solve_step(0.1);  // converged state at t = 0.1, then perturb around a non-trivial point
  }
  std::vector<double> kick(size_t(f.n_free_dofs()), 0.0);
  for (size_t i = 0; i < kick.size(); ++i) kick[i] = 0.01 * std::sin(1.0 + 3.0 * double(i));
  f.update(kick, 1.0);
  f.assemble(true);
  const int n = f.n_free_dofs();
  std::vector<double> R0(f.residual().begin(), f.residual().end());
  double scale = 0;
  for (PetscInt i = 0; i < n; ++i) {
    PetscScalar v;
    MatGetValues(f.jacobian(), 1, &i, 1, &i, &v);
    scale = std::max(scale, std::abs(v));
  }
  const double h = 1e-6;
  std::vector<double> e(size_t(n), 0.0), Rp, Rm;
  for (int j = 0; j < n; ++j) {
    e.assign(size_t(n), 0.0);
    e[size_t(j)] = 1;
    f.update(e, h);
    f.assemble(false);
    Rp.assign(f.residual().begin(), f.residual().end());
    f.update(e, -2 * h);
    f.assemble(false);
    Rm.assign(f.residual().begin(), f.residual().end());
    f.update(e, h);
    for (PetscInt i = 0; i < n; ++i) {
      PetscScalar v = 0;
      PetscInt col = j;
      MatGetValues(f.jacobian(), 1, &i, 1, &col, &v);
      EXPECT_NEAR((Rp[size_t(i)] - Rm[size_t(i)]) / (2 * h), v, 1e-6 * scale) << "J(" << i << "," << j << ")";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Modes, FieldJacobianFD,
                         testing::Combine(testing::Values(TimeMode::static_, TimeMode::theta, TimeMode::bdf2),
                                          testing::Bool()),
                         [](const auto& info) {
                           const TimeMode m = std::get<0>(info.param);
                           return std::string(m == TimeMode::static_ ? "static"
                                              : m == TimeMode::theta ? "dynamic"
                                                                     : "bdf2") +
                                  (std::get<1>(info.param) ? "_fbar" : "_q1");
                         });
