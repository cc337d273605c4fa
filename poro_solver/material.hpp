#pragma once
// The poroelastic mixture of the paper (section 3.3 and the numerical examples), plane strain:
//   psi = psi_skel(C) + psi_vol(s) + psi_pen(J, s),   s = J (1 - phi)  (solid volume ratio)
//   psi_skel = c (tr C - 3) + c/beta (J^(-2 beta) - 1) + c~ (tr C - 3)^alpha        ex1:strainenergysp
//   psi_vol  = kappa [s/(1 - phi0) - 1 - ln(s/(1 - phi0))]                          ex1:addstrainenergysp
//   psi_pen  = eta [J phi/phi0 - 1/phi0 - ln(J phi/phi0)],  J phi = J - s
// Porosity from eq:poro_constitutive2, p = -d psi/ds at fixed C:
//   g(s) = kappa (1/s - 1/(1 - phi0)) + eta (1/phi0 - 1/(J - s)) - p = 0,
// strictly decreasing in s on (0, J), so a root is unique; it exists for every (J, p) if eta > 0.
// Stress eq:poro_constitutive1: S = 2 d psi/dC|_s - p J C^-1
//   = 2c I - 2c J^(-2 beta) C^-1 + 2 alpha c~ (tr C - 3)^(alpha - 1) I + (eta (1/phi0 - 1/(J phi)) - p) J C^-1.
// Material permeability eq:kozcar: K = K0 (1 - phi0^2)/phi0^3 (J phi)^3 / (1 - (J phi)^2);
// spatial k = J^-1 F K F^T. In plane strain tr C = C11 + C22 + 1.
#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>

#include "fem/dual.hpp"
#include "poro_solver/tensor2.hpp"

namespace asperity::poro {

struct PoroMaterial {
  double E = 0, nu = 0;  // skeleton Neo-Hookean part
  double c_tilde = 0;    // c~ of the (tr C - 3)^alpha term
  int alpha = 2;
  double kappa = 0, eta = 0;  // psi_vol, psi_pen
  double phi0 = 0.5;          // initial porosity
  double K0 = 0;              // initial material permeability (m^2)
  bool kozeny_carman = true;  // false: K = K0 (constant material permeability)
  double viscosity = 0;       // fluid dynamic viscosity (Pa s)
  double fluid_density = 0, solid_density = 0;

  double c() const { return E / (4 * (1 + nu)); }
  double beta() const { return nu / (1 - 2 * nu); }
};

// Why a point has no admissible state (the caller names the element).
struct PorosityFailure {
  std::string reason;
};

template <class T>
struct PorosityState {
  T s, phi, Jphi;
};

// Solves g(s) = 0 on (0, J) with a bracketed Newton method in double precision, then carries the
// derivatives by the implicit function theorem: ds = -(g_J dJ + g_p dp) / g_s.
template <class T>
PorosityState<T> solve_porosity(const PoroMaterial& m, const T& J, const T& p) {
  const double Jv = val(J), pv = val(p), k = m.kappa, e = m.eta, f0 = m.phi0;
  auto g = [&](double s) { return k * (1 / s - 1 / (1 - f0)) + e * (1 / f0 - 1 / (Jv - s)) - pv; };
  if (!(Jv > 0)) throw PorosityFailure{"J = " + std::to_string(Jv) + " <= 0"};
  if (e == 0 && !(k / Jv - k / (1 - f0) - pv < 0))
    throw PorosityFailure{"no porosity in (0, 1) carries pore pressure p = " + std::to_string(pv) +
                          " Pa at J = " + std::to_string(Jv) +
                          " (the skeleton is compressed until its pores close); eta = 0 "
                          "removes the penalty psi_pen that keeps the porosity positive"};
  double lo = 0, hi = Jv, s = std::min(Jv * (1 - f0), 0.5 * Jv);
  for (int it = 0; it < 200; ++it) {
    double gs = g(s);
    if (gs > 0) lo = s;
    else hi = s;  // g decreases
    double dg = -k / (s * s) - e / ((Jv - s) * (Jv - s));
    double next = s - gs / dg;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    double step = std::abs(next - s);
    s = next;
    if (step <= 1e-15 * Jv || hi - lo <= 1e-15 * Jv) break;
  }
  const double Jphi_v = Jv - s;
  const double gs = -k / (s * s) - e / (Jphi_v * Jphi_v), gJ = e / (Jphi_v * Jphi_v);
  PorosityState<T> out;
  if constexpr (std::is_same_v<T, double>) {
    out.s = s;
  } else {
    out.s = T(s, -(gJ * J.d - p.d) / gs);
  }
  out.Jphi = J - out.s;
  out.phi = out.Jphi / J;
  if (!(val(out.phi) > 0 && val(out.phi) < 1))
    throw PorosityFailure{"porosity " + std::to_string(val(out.phi)) + " outside (0, 1)"};
  return out;
}

// Material permeability (scalar, isotropic).
template <class T>
T material_permeability(const PoroMaterial& m, const T& Jphi) {
  if (!m.kozeny_carman) return T(m.K0);
  if (!(val(Jphi) > 0 && val(Jphi) < 1))
    throw PorosityFailure{"Kozeny-Carman needs 0 < J phi < 1, got J phi = " + std::to_string(val(Jphi))};
  const double f0 = m.phi0;
  return (m.K0 * (1 - f0 * f0) / (f0 * f0 * f0)) * Jphi * Jphi * Jphi / (1.0 - Jphi * Jphi);
}

// Second Piola-Kirchhoff stress of the mixture (eq:poro_constitutive1).
template <class T>
M2<T> mixture_stress(const PoroMaterial& m, const M2<T>& C, const M2<T>& Cinv, const T& J, const T& Jphi, const T& p) {
  using std::exp, std::log;
  const double c = m.c(), beta = m.beta();
  T I1m3 = trace(C) - 2.0;  // tr C - 3 with C33 = 1
  T Jm2b = beta == 0 ? T(1.0) : exp((-2 * beta) * log(J));
  T iso = 2 * c + (2.0 * m.alpha * m.c_tilde) * ipow(I1m3, m.alpha - 1);
  T vol = (m.eta * (1 / m.phi0 - 1.0 / Jphi) - p) * J - (2 * c) * Jm2b;
  M2<T> S = vol * Cinv;
  S.a += iso;
  S.d += iso;
  return S;
}

// Free energy density per reference volume at fixed solid volume ratio s (for tests of the
// stress and of the porosity equation).
template <class T>
T mixture_energy(const PoroMaterial& m, const M2<T>& C, const T& J, const T& s) {
  using std::exp, std::log;
  const double c = m.c(), beta = m.beta(), f0 = m.phi0;
  T I1m3 = trace(C) - 2.0;
  T skel = c * I1m3 + m.c_tilde * ipow(I1m3, m.alpha) +
           (beta == 0 ? (-2 * c) * log(J) : (c / beta) * (exp((-2 * beta) * log(J)) - 1.0));
  T r = s / (1 - f0);
  T psi_vol = m.kappa * (r - 1.0 - log(r));
  T Jphi = J - s;
  T psi_pen = m.eta * (Jphi / f0 - 1 / f0 - log(Jphi / f0));
  return skel + psi_vol + psi_pen;
}

}  // namespace asperity::poro
