// The poro constitutive law: the porosity equation and its implicit derivatives, the stress as
// the derivative of the free energy, Kozeny-Carman, and the messages for inadmissible states.
#include <gtest/gtest.h>

#include <cmath>

#include "poro_solver/material.hpp"

using namespace asperity;
using namespace asperity::poro;

namespace {
// The leakage-test layer of the paper (section 6.1).
PoroMaterial leakage_layer() {
  PoroMaterial m;
  m.E = 0.25e6;
  m.nu = 0.0;
  m.c_tilde = 0.25e6;
  m.alpha = 8;
  m.kappa = 0.8e6;
  m.eta = 1e3;
  m.phi0 = 0.5;
  m.K0 = 4.6e-10;
  m.viscosity = 1e-3;
  return m;
}

double pressure_of(const PoroMaterial& m, double J, double s) {
  return m.kappa * (1 / s - 1 / (1 - m.phi0)) + m.eta * (1 / m.phi0 - 1 / (J - s));
}
}  // namespace

TEST(PoroMaterial, ReferenceStateHasZeroPressureAndInitialPorosity) {
  PoroMaterial m = leakage_layer();
  PorosityState<double> s = solve_porosity(m, 1.0, 0.0);
  EXPECT_NEAR(s.phi, m.phi0, 1e-14);
  EXPECT_NEAR(material_permeability(m, s.Jphi), m.K0, 1e-13 * m.K0);
}

TEST(PoroMaterial, PorositySolvesTheConstitutiveEquation) {
  PoroMaterial m = leakage_layer();
  for (double J : {0.55, 0.8, 1.0, 1.3})
    for (double p : {-2e5, 0.0, 1e4, 5e5}) {
      PorosityState<double> s = solve_porosity(m, J, p);
      EXPECT_GT(s.phi, 0);
      EXPECT_LT(s.phi, 1);
      EXPECT_NEAR(pressure_of(m, J, s.s), p, 1e-8 * (std::abs(p) + m.kappa)) << "J " << J << " p " << p;
    }
}

TEST(PoroMaterial, PorosityDerivativesMatchFiniteDifferences) {
  PoroMaterial m = leakage_layer();
  const double J = 0.9, p = 3e4, hJ = 1e-7, hp = 1e-2;
  PorosityState<Dual<2>> s = solve_porosity(m, Dual<2>::variable(J, 0), Dual<2>::variable(p, 1));
  auto phi = [&](double j, double q) { return solve_porosity(m, j, q).phi; };
  EXPECT_NEAR(s.phi.d[0], (phi(J + hJ, p) - phi(J - hJ, p)) / (2 * hJ), 1e-7);
  EXPECT_NEAR(s.phi.d[1], (phi(J, p + hp) - phi(J, p - hp)) / (2 * hp), 1e-12);
  auto K = [&](double j, double q) { return material_permeability(m, solve_porosity(m, j, q).Jphi); };
  Dual<2> Kd = material_permeability(m, s.Jphi);
  EXPECT_NEAR(Kd.d[0], (K(J + hJ, p) - K(J - hJ, p)) / (2 * hJ), 1e-6 * std::abs(Kd.d[0]));
  EXPECT_NEAR(Kd.d[1], (K(J, p + hp) - K(J, p - hp)) / (2 * hp), 1e-6 * std::abs(Kd.d[1]));
}

TEST(PoroMaterial, StressIsTheEnergyDerivativeAtFixedSolidVolume) {
  // S = 2 d psi/dC |_s - p J C^-1 with p from the porosity equation (eq:poro_constitutive1/2).
  for (double nu : {0.0, 0.3}) {
    PoroMaterial m = leakage_layer();
    m.nu = nu;
    M2<double> F{1.05, 0.12, -0.07, 0.93};
    M2<double> C = transpose(F) * F;
    const double J = det(F), s = 0.47;
    const double p = pressure_of(m, J, s);
    M2<double> Ci = inverse(C, det(C));
    M2<double> S = mixture_stress(m, C, Ci, J, J - s, p);
    auto psi = [&](M2<double> Cp) { return mixture_energy(m, Cp, std::sqrt(det(Cp)), s); };
    const double h = 1e-6;
    double dpsi[2][2];
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) {
        M2<double> Cp = C, Cm = C;
        double* ep = i == 0 ? (j == 0 ? &Cp.a : &Cp.b) : (j == 0 ? &Cp.c : &Cp.d);
        double* em = i == 0 ? (j == 0 ? &Cm.a : &Cm.b) : (j == 0 ? &Cm.c : &Cm.d);
        // symmetric perturbation of C_ij and C_ji
        *ep += h;
        *em -= h;
        if (i != j) {
          double* fp = i == 0 ? &Cp.c : &Cp.b;
          double* fm = i == 0 ? &Cm.c : &Cm.b;
          *fp += h;
          *fm -= h;
        }
        dpsi[i][j] = (psi(Cp) - psi(Cm)) / (2 * h) / (i == j ? 1 : 2);
      }
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j)
        EXPECT_NEAR(S(i, j), 2 * dpsi[i][j] - p * J * Ci(i, j), 1e-5 * m.E) << "nu " << nu << " " << i << j;
    // and p = -d psi / ds at fixed C
    const double hs = 1e-7;
    double dpsi_ds = (mixture_energy(m, C, J, s + hs) - mixture_energy(m, C, J, s - hs)) / (2 * hs);
    EXPECT_NEAR(p, -dpsi_ds, 1e-6 * m.kappa);
  }
}

TEST(PoroMaterial, NoAdmissiblePorosityIsReportedWithTheReason) {
  PoroMaterial m = leakage_layer();
  m.eta = 0;  // no penalty: compressing the skeleton can close the pores
  try {
    solve_porosity(m, 0.45, 0.0);
    FAIL() << "expected a PorosityFailure";
  } catch (const PorosityFailure& f) {
    EXPECT_NE(f.reason.find("no porosity in (0, 1)"), std::string::npos) << f.reason;
    EXPECT_NE(f.reason.find("eta = 0"), std::string::npos) << f.reason;
  }
  PoroMaterial kc = leakage_layer();
  EXPECT_THROW(material_permeability(kc, 1.0), PorosityFailure);
  EXPECT_THROW(material_permeability(kc, 0.0), PorosityFailure);
}
