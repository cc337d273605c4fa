#pragma once
// Element kernels of the poroelastic layer (weak form eq:w_poro plus stabilisation), written once
// for a scalar type T: T = double gives residuals, T = Dual<20> residuals and the exact tangent.
// Unknowns of a cell, node-major: x[5a + 0, 1] skeleton displacement d, x[5a + 2, 3] fluid
// velocity v, x[5a + 4] pore pressure p. The kernels know nothing of global numbering.
//
// Per cell the residual is split into a rate part (time differences over dt) and the rest G, so
// that one-step-theta reads R = rate + theta G(new) + (1 - theta) G(old).
#include <Eigen/Dense>
#include <array>
#include <string>

#include "fem/errors.hpp"
#include "poro_solver/material.hpp"

namespace asperity::poro::kernels {

constexpr int kNodes = 4, kComponents = 5, kLocal = kNodes * kComponents;
using Grads = Eigen::Matrix<double, 2, 4>;  // column a = reference gradient of N_a (w.r.t. X)
using Values = Eigen::Matrix<double, 4, 1>;

// Shape data at one point of a cell (volume or facet quadrature point).
struct PointShape {
  Values N;
  Grads dN;
  double w = 0;  // reference weight (JxW, or the facet's quadrature weight)
};

// Step parameters shared by every cell.
struct StepParameters {
  double theta = 1, dt = 1;
  bool steady = false;   // no time derivatives at all (the stationary problem)
  bool inertia = false;  // skeleton and fluid inertia (time.mode dynamic)
  double pspg = 0.5;     // factor delta of the Darcy-residual pressure stabilisation
};

// Everything one point needs besides the unknowns.
struct PointState0 {
  double Jphi0 = 0;  // J phi of the accepted state (volume points)
};

template <class T>
struct PointFields {
  M2<T> F, Fi;  // deformation gradient and its inverse
  T J, p, phi, Jphi, K;
  V2<T> Gp, gp;  // pressure gradient: reference, spatial
  V2<T> v, vs;   // fluid and skeleton velocity
  M2<T> gv;      // spatial velocity gradient of the fluid
};

// Nodal values of a cell as T.
template <class T>
struct CellUnknowns {
  V2<T> d[4], v[4], vs[4];
  T p[4];
};

// Old nodal values of a cell.
struct CellOld {
  double d[4][2] = {}, v[4][2] = {}, vs[4][2] = {}, p[4] = {};
};

template <class T>
CellUnknowns<T> cell_unknowns(const T* x, const CellOld& old, const StepParameters& sp) {
  CellUnknowns<T> u;
  const double th = sp.theta, dt = sp.dt;
  for (int a = 0; a < 4; ++a) {
    u.d[a] = {x[5 * a], x[5 * a + 1]};
    u.v[a] = {x[5 * a + 2], x[5 * a + 3]};
    u.p[a] = x[5 * a + 4];
    if (sp.steady) {
      u.vs[a] = {T(0.0), T(0.0)};
    } else {
      // d1 - d0 = dt (theta vs1 + (1 - theta) vs0)
      for (int i = 0; i < 2; ++i) {
        T vi = (1 / (th * dt)) * ((i == 0 ? u.d[a].x : u.d[a].y) - old.d[a][i]) - ((1 - th) / th) * old.vs[a][i];
        (i == 0 ? u.vs[a].x : u.vs[a].y) = vi;
      }
    }
  }
  return u;
}

// Fields at a point; throws LocalStateError naming the cell for inadmissible states.
template <class T>
PointFields<T> point_fields(const PoroMaterial& m, const CellUnknowns<T>& u, const PointShape& ps, int cell,
                            int point) {
  PointFields<T> f;
  f.F = M2<T>::identity();
  f.p = T(0.0);
  for (int a = 0; a < 4; ++a) {
    const double gx = ps.dN(0, a), gy = ps.dN(1, a), Na = ps.N[a];
    f.F.a += gx * u.d[a].x;
    f.F.b += gy * u.d[a].x;
    f.F.c += gx * u.d[a].y;
    f.F.d += gy * u.d[a].y;
    f.p += Na * u.p[a];
    f.Gp.x += gx * u.p[a];
    f.Gp.y += gy * u.p[a];
    f.v = f.v + Na * u.v[a];
    f.vs = f.vs + Na * u.vs[a];
  }
  f.J = det(f.F);
  if (!(val(f.J) > 0)) throw InvertedElementError(cell, point, val(f.J));
  f.Fi = inverse(f.F, f.J);
  f.gp = transpose(f.Fi) * f.Gp;
  M2<T> Gv;  // reference gradient of v
  for (int a = 0; a < 4; ++a) {
    const double gx = ps.dN(0, a), gy = ps.dN(1, a);
    Gv.a += gx * u.v[a].x;
    Gv.b += gy * u.v[a].x;
    Gv.c += gx * u.v[a].y;
    Gv.d += gy * u.v[a].y;
  }
  f.gv = Gv * f.Fi;
  try {
    PorosityState<T> st = solve_porosity(m, f.J, f.p);
    f.phi = st.phi;
    f.Jphi = st.Jphi;
    f.K = material_permeability(m, f.Jphi);
  } catch (const PorosityFailure& e) {
    throw LocalStateError("element " + std::to_string(cell) + ", point " + std::to_string(point) + ": " + e.reason);
  }
  return f;
}

// Volume sources of a manufactured solution at a point (zero otherwise): f_d per reference volume,
// f_v and f_p per current volume.
struct PointSources {
  Eigen::Vector2d f_d = Eigen::Vector2d::Zero(), f_v = Eigen::Vector2d::Zero();
  double f_p = 0;
};

// Volume terms at one point: adds w * (integrand) to rate[] and G[] (kLocal entries each).
// tau_u: coefficient of the undrained-limit pressure stabilisation of the cell (m^2/Pa).
template <class T>
void volume_point(const PoroMaterial& m, const StepParameters& sp, const CellUnknowns<T>& u, const CellOld& old,
                  const PointShape& ps, const PointState0& s0, const PointSources& src, double tau_u, int cell,
                  int point, T* rate, T* G) {
  const PointFields<T> f = point_fields(m, u, ps, cell, point);
  const M2<T> FiT = transpose(f.Fi);
  const M2<T> C = transpose(f.F) * f.F, Cinv = f.Fi * FiT;
  const M2<T> P = f.F * mixture_stress(m, C, Cinv, f.J, f.Jphi, f.p);
  const M2<T> binv = FiT * f.Fi, b = f.F * transpose(f.F);
  const double mu = m.viscosity, w = ps.w;
  const T drag_coef = mu * f.phi * f.J / f.K;  // sigma = mu phi k^-1 = drag_coef F^-T F^-1
  const V2<T> rel = f.v - f.vs;
  const V2<T> seep = f.phi * rel;
  const V2<T> drag = drag_coef * (binv * rel);
  const V2<T> fv = {T(src.f_v.x()), T(src.f_v.y())};
  // Strong residual of the fluid momentum (rest and rate parts), for the Darcy stabilisation.
  V2<T> Rm = f.gp + drag - fv, Rm_rate;
  V2<T> as, dv_dt;
  if (sp.inertia && !sp.steady) {
    V2<T> v_old = {T(0.0), T(0.0)}, vs_old = v_old;
    for (int a = 0; a < 4; ++a) {
      v_old = v_old + ps.N[a] * V2<T>{T(old.v[a][0]), T(old.v[a][1])};
      vs_old = vs_old + ps.N[a] * V2<T>{T(old.vs[a][0]), T(old.vs[a][1])};
    }
    dv_dt = (1 / sp.dt) * (f.v - v_old);
    as = (1 / sp.dt) * (f.vs - vs_old);
    Rm = Rm - m.fluid_density * (f.gv * f.vs);
    Rm_rate = m.fluid_density * dv_dt;
  }
  const T kmu = f.K / (mu * f.J);  // k / mu = kmu F F^T
  const V2<T> flux_stab = (sp.pspg * kmu) * (b * Rm);
  const V2<T> flux_stab_rate = (sp.pspg * kmu) * (b * Rm_rate);
  const T Jw = f.J * w;
  const double rho_s = (1 - m.phi0) * m.solid_density;
  V2<T> Gp0;
  if (!sp.steady)
    for (int a = 0; a < 4; ++a) {
      Gp0.x += ps.dN(0, a) * old.p[a];
      Gp0.y += ps.dN(1, a) * old.p[a];
    }
  for (int a = 0; a < 4; ++a) {
    const double Na = ps.N[a];
    const V2<double> dNa = {ps.dN(0, a), ps.dN(1, a)};
    const V2<T> gNa = FiT * dNa;  // spatial gradient of N_a
    const V2<T> PdN = P * dNa;
    // Mixture momentum (reference configuration).
    const V2<T> mix = PdN - (Na * f.J * f.phi) * (f.gp + drag);
    G[5 * a] += w * (mix.x - Na * src.f_d.x());
    G[5 * a + 1] += w * (mix.y - Na * src.f_d.y());
    // Fluid momentum (current configuration): -(div dv, p) + (dv, drag) - (dv, rho v_s.grad v).
    V2<T> fl = Na * (drag - fv) - f.p * gNa;
    if (sp.inertia && !sp.steady) fl = fl - (Na * m.fluid_density) * (f.gv * f.vs);
    G[5 * a + 2] += Jw * fl.x;
    G[5 * a + 3] += Jw * fl.y;
    // Mass balance: -(grad dp, phi (v - v_s)) - (dp, f_p) + stabilisation.
    G[5 * a + 4] += Jw * (dot(gNa, flux_stab) - dot(gNa, seep) - Na * src.f_p);
    if (sp.steady) continue;
    // Rates: d(J phi)/dt per reference volume, the undrained-limit stabilisation, inertia.
    rate[5 * a + 4] += w * (Na * (f.Jphi - s0.Jphi0) / sp.dt) + (w * tau_u / sp.dt) * dot(f.Gp - Gp0, dNa) +
                       Jw * dot(gNa, flux_stab_rate);
    if (sp.inertia) {
      rate[5 * a] += (w * rho_s * Na) * as.x;
      rate[5 * a + 1] += (w * rho_s * Na) * as.y;
      rate[5 * a + 2] += (Jw * Na * m.fluid_density) * dv_dt.x;
      rate[5 * a + 3] += (Jw * Na * m.fluid_density) * dv_dt.y;
    }
  }
}

// Conditions on one boundary facet point.
struct FacetConditions {
  bool has_pressure = false;
  double pressure = 0;    // prescribed fluid pressure (traction -p n)
  double no_outflow = 0;  // weight chi in [0, 1] of the no-outflow Nitsche terms (eq:w_contact_f)
  double inv_gamma = 0;   // Nitsche penalty 1 / gamma_P (Pa s / m)
  double robin = 0;       // Robin weight beta of a coupled pore-pressure condition (Pa s / m)
};

// Facet terms at one facet point of face `face` (vertices face and face + 1 of the cell):
// the weak pressure condition, the mass flux through the boundary and the no-outflow terms.
template <class T>
void facet_point(const PoroMaterial& m, const CellUnknowns<T>& u, const double (*X)[2], int face, const PointShape& ps,
                 const FacetConditions& fc, int cell, int point, T* G) {
  using std::sqrt;
  const PointFields<T> f = point_fields(m, u, ps, cell, point);
  const int A = face, B = (face + 1) % 4;
  // Current facet tangent per unit reference coordinate s in [-1, 1], outward normal times da.
  const T tx = 0.5 * ((X[B][0] + u.d[B].x) - (X[A][0] + u.d[A].x));
  const T ty = 0.5 * ((X[B][1] + u.d[B].y) - (X[A][1] + u.d[A].y));
  const V2<T> nda = {ps.w * ty, -(ps.w * tx)};
  const T da = sqrt(nda.x * nda.x + nda.y * nda.y);
  const V2<T> rel = f.v - f.vs;
  const T flux = f.phi * dot(rel, nda);  // phi (v - v_s) . n da
  const double chi = fc.no_outflow;
  T normal_rel = dot(rel, nda) / da;  // (v - v_s) . n
  for (int a = 0; a < 4; ++a) {
    const double Na = ps.N[a];
    if (Na == 0) continue;
    if (fc.has_pressure) {
      G[5 * a + 2] += ((1 - chi) * Na * fc.pressure) * nda.x;  // contact replaces it
      G[5 * a + 3] += ((1 - chi) * Na * fc.pressure) * nda.y;
    }
    G[5 * a + 4] += ((1 - chi) * Na) * flux;
    if (fc.robin > 0) {
      // Robin part of the coupled pressure condition: + beta <dv, (w . n) n>, w . n = flux / da.
      const T r = ((1 - chi) * Na * fc.robin) * flux / da;
      G[5 * a + 2] += r * nda.x;
      G[5 * a + 3] += r * nda.y;
    }
    if (chi > 0) {
      // Consistency <dv, p n>, penalty (1/gamma) <(dv - dd) . n, (v - v_s) . n>.
      const T pen = (chi * Na * fc.inv_gamma) * normal_rel;
      G[5 * a + 2] += (chi * Na) * f.p * nda.x + pen * nda.x;
      G[5 * a + 3] += (chi * Na) * f.p * nda.y + pen * nda.y;
      G[5 * a] -= pen * nda.x;
      G[5 * a + 1] -= pen * nda.y;
    }
  }
}

}  // namespace asperity::poro::kernels
