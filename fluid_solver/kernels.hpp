#pragma once
// Point kernels of the CutFEM Navier-Stokes fluid (eq:w_fluid, the face-oriented stabilisation
// and ghost penalty of eq:w_ghostpenalty, Nitsche's method eq:w_fsi), written once for a scalar
// type T: T = double gives residuals, T = Dual<N> residuals and the exact tangent.
// Unknowns of a cell, node-major: x[3a + 0, 1] velocity, x[3a + 2] pressure. Nodes counter-
// clockwise from the lower left of the (axis-aligned) cell. docs/fluid.md states every term.
#include <Eigen/Dense>
#include <cmath>

#include "fem/dual.hpp"
#include "fem/q1.hpp"

namespace asperity::fluid::kernels {

using Vec2 = Eigen::Vector2d;
constexpr int kNodes = 4, kComponents = 3, kLocal = 12;

struct Flow {
  double rho = 1, mu = 1;
};

// Stabilisation parameters (dimensionless), docs/fluid.md.
struct Stabilisation {
  double convective = 0.01;     // gamma_beta: streamline CIP, rho |u.n| h^2 [d_n u][d_n v]
  double divergence = 0.05;     // gamma_div: rho |u| h^2 [div u][div v]
  double pressure = 0.2;        // gamma_p: h^2 / ((mu + nu_gd)/h + rho |u| + rho h/dt) [d_n p][d_n q]
  // nu_gd (Pa s): grad-div nu_gd (div u, div v); it joins mu in the pressure weight (water at rest)
  double grad_div = 0;
  double ghost_viscous = 0.05;  // gamma_nu: (mu h + rho h^3/dt) [d_n u][d_n v] on ghost faces
  // Ghost weight: 1 next to cut cells with less fluid than this, fading linearly to 0 at a full
  // cell; 1 = no fading (full weight on every face of a cut cell)
  double ghost_full_below = 1;
  double nitsche = 10;  // 1/gamma of eq:w_fsi
  // the penalty acts on the mean of u - g over a cut cell's boundary pieces of each body (true)
  // or at every quadrature point (false); docs/fluid.md
  bool nitsche_mean_penalty = true;
  // The symmetric form needs the penalty on the whole trace for its stability: pointwise there.
  bool mean_penalty() const { return nitsche_mean_penalty && nitsche_adjoint > 0; }
  // adjoint term of the viscous part: +1 the paper's skew form (stable for any penalty), -1 the
  // symmetric one (adjoint consistent; needs the penalty to dominate)
  double nitsche_adjoint = 1;
};

// Time derivative du/dt ~ (c0 u + c1 u_old + c2 u_older) / dt: backward Euler (1, -1, 0) or
// BDF2 (3/2, -2, 1/2).
struct StepParameters {
  bool steady = true;
  double dt = 1;
  double c0 = 1, c1 = -1, c2 = 0;
  double sigma(double rho) const { return steady ? 0.0 : rho * c0 / dt; }  // reaction scale
};

template <class T>
struct Fields {
  T u[2], g[2][2], p, gp[2];  // g[i][j] = d u_i / d x_j
};

template <class T>
Fields<T> fields(const T* x, const BoxShape& s) {
  Fields<T> f;
  for (int i = 0; i < 2; ++i) {
    f.u[i] = T(0.0), f.gp[i] = T(0.0);
    for (int j = 0; j < 2; ++j) f.g[i][j] = T(0.0);
  }
  f.p = T(0.0);
  for (int a = 0; a < 4; ++a) {
    for (int i = 0; i < 2; ++i) {
      f.u[i] += s.N[a] * x[3 * a + i];
      for (int j = 0; j < 2; ++j) f.g[i][j] += s.dN[a][j] * x[3 * a + i];
      f.gp[i] += s.dN[a][i] * x[3 * a + 2];
    }
    f.p += s.N[a] * x[3 * a + 2];
  }
  return f;
}

template <class T>
T speed(const T* u) {
  using std::sqrt;
  // Smoothed |u|: differentiable at rest (the stabilisation scales with it).
  return sqrt(u[0] * u[0] + u[1] * u[1] + 1e-30);
}

// Volume terms at one point of weight w: momentum rho (u - u_old)/dt + rho u.grad u
// - div(2 mu eps(u)) + grad p - nu_gd grad div u = f and continuity div u = 0 (tested with +q).
template <class T>
void volume_point(const Flow& fl, const Stabilisation& st, const StepParameters& sp, const T* x, const double* u_old,
                  const double* u_older, const BoxShape& s, double w, const double* f, T* R) {
  const Fields<T> F = fields(x, s);
  T conv[2], eps[2][2];
  for (int i = 0; i < 2; ++i) {
    conv[i] = F.u[0] * F.g[i][0] + F.u[1] * F.g[i][1];
    for (int j = 0; j < 2; ++j) eps[i][j] = 0.5 * (F.g[i][j] + F.g[j][i]);
  }
  T rate[2] = {T(0.0), T(0.0)};
  if (!sp.steady) {
    double hist[2] = {0, 0};  // c1 u_old + c2 u_older
    for (int a = 0; a < 4; ++a)
      for (int i = 0; i < 2; ++i) hist[i] += s.N[a] * (sp.c1 * u_old[2 * a + i] + sp.c2 * u_older[2 * a + i]);
    for (int i = 0; i < 2; ++i) rate[i] = (sp.c0 * F.u[i] + hist[i]) * (fl.rho / sp.dt);
  }
  const T div = F.g[0][0] + F.g[1][1];
  const T p_eff = F.p - st.grad_div * div;  // grad-div acts like a pressure -nu_gd div u
  for (int a = 0; a < 4; ++a) {
    for (int i = 0; i < 2; ++i) {
      T r = s.N[a] * (rate[i] + fl.rho * conv[i] - f[i]) - p_eff * s.dN[a][i];
      for (int j = 0; j < 2; ++j) r += (2 * fl.mu) * eps[i][j] * s.dN[a][j];
      R[3 * a + i] += w * r;
    }
    R[3 * a + 2] += (w * s.N[a]) * div;
  }
}

// Face terms at one point of an interior face with unit normal n (from cell 1 to cell 2), face
// size h (the cells' extent across the face) and weight w. x1, x2: the two cells' unknowns; R
// has 24 entries (cell 1's 12, then cell 2's). Ghost faces add the viscous ghost penalty times
// their weight `ghost` (0: not a ghost face).
template <class T>
void face_point(const Flow& fl, const Stabilisation& st, const StepParameters& sp, const T* x1, const T* x2,
                const BoxShape& s1, const BoxShape& s2, const Vec2& n, double h, double w, double ghost, T* R) {
  const Fields<T> A = fields(x1, s1), B = fields(x2, s2);
  T jump_u[2], jump_p = T(0.0), u_mean[2];
  for (int i = 0; i < 2; ++i) {
    jump_u[i] = (A.g[i][0] - B.g[i][0]) * n.x() + (A.g[i][1] - B.g[i][1]) * n.y();
    jump_p += (A.gp[i] - B.gp[i]) * n[i];
    u_mean[i] = 0.5 * (A.u[i] + B.u[i]);
  }
  const T jump_div = (A.g[0][0] + A.g[1][1]) - (B.g[0][0] + B.g[1][1]);
  using std::sqrt;
  const T un = u_mean[0] * n.x() + u_mean[1] * n.y();
  const T abs_un = sqrt(un * un + 1e-30);
  const T U = speed(u_mean);
  const double sigma = sp.sigma(fl.rho);
  const T c_u =
      st.convective * fl.rho * abs_un * (h * h) + T(ghost * st.ghost_viscous * (fl.mu * h + sigma * h * h * h));
  const T c_div = st.divergence * fl.rho * U * (h * h);
  const T c_p = st.pressure * (h * h) / ((fl.mu + st.grad_div) / h + fl.rho * U + sigma * h);
  for (int side = 0; side < 2; ++side) {
    const BoxShape& s = side == 0 ? s1 : s2;
    const double sign = side == 0 ? 1.0 : -1.0;
    T* Rs = R + 12 * side;
    for (int a = 0; a < 4; ++a) {
      const double dn = sign * (s.dN[a][0] * n.x() + s.dN[a][1] * n.y());  // [d_n N_a]
      for (int i = 0; i < 2; ++i) Rs[3 * a + i] += w * (c_u * jump_u[i] * dn + c_div * jump_div * (sign * s.dN[a][i]));
      Rs[3 * a + 2] += w * c_p * jump_p * dn;
    }
  }
}

// Nitsche terms of eq:w_fsi at one point of an embedded boundary with unit normal n (out of the
// fluid), prescribed velocity g, cell size h, weight w: the flux and adjoint terms
//   -<v, sigma n> - <q n - 2 mu eps(v) n, u - g>
// and, with weight w_pen, the penalty phi/(gamma h) <v, u - g>,
//   phi = mu + rho |u| h / 6 + rho h^2 / (12 dt).
template <class T>
void nitsche_point(const Flow& fl, const Stabilisation& st, const StepParameters& sp, const T* x, const BoxShape& s,
                   const Vec2& n, const double* g, double h, double w, double w_pen, T* R) {
  const Fields<T> F = fields(x, s);
  T sn[2], du[2];
  for (int i = 0; i < 2; ++i) {
    sn[i] = -F.p * n[i];
    for (int j = 0; j < 2; ++j) sn[i] += fl.mu * (F.g[i][j] + F.g[j][i]) * n[j];
    du[i] = F.u[i] - g[i];
  }
  const double sigma = sp.sigma(fl.rho);
  const T phi = fl.mu + fl.rho * speed(F.u) * (h / 6) + sigma * h * h / 12;
  const T pen = phi * (st.nitsche / h);
  const T du_n = du[0] * n.x() + du[1] * n.y();
  for (int a = 0; a < 4; ++a) {
    const double dNn = s.dN[a][0] * n.x() + s.dN[a][1] * n.y();
    const T dN_du = s.dN[a][0] * du[0] + s.dN[a][1] * du[1];
    for (int k = 0; k < 2; ++k)
      R[3 * a + k] += w * (-s.N[a] * sn[k] + st.nitsche_adjoint * fl.mu * (dNn * du[k] + n[k] * dN_du)) +
                      w_pen * pen * s.N[a] * du[k];
    R[3 * a + 2] -= (w * s.N[a]) * du_n;
  }
}

// The Nitsche penalty on the mean of u - g over a cut cell's boundary pieces of one body
// (nitsche_mean_penalty): phi/(gamma h) |Gamma_K|^-1 <v, 1> . <u - g, 1>. One constraint per
// cell, body and component, so a strong penalty cannot pin a cut cell's bilinear velocity to zero
// along a curve or past a corner inside the cell (docs/fluid.md, "Penalty locking").
template <class T>
struct MeanPenalty {
  T du[2] = {T(0.0), T(0.0)}, u[2] = {T(0.0), T(0.0)};  // integrals of u - g and u
  double N[4] = {0, 0, 0, 0}, length = 0;
};

template <class T>
void accumulate_mean_penalty(const T* x, const BoxShape& s, const double* g, double w, MeanPenalty<T>& m) {
  T u[2] = {T(0.0), T(0.0)};
  for (int a = 0; a < 4; ++a)
    for (int i = 0; i < 2; ++i) u[i] += s.N[a] * x[3 * a + i];
  for (int i = 0; i < 2; ++i) m.du[i] += w * (u[i] - g[i]), m.u[i] += w * u[i];
  for (int a = 0; a < 4; ++a) m.N[a] += w * s.N[a];
  m.length += w;
}

template <class T>
T mean_penalty_factor(const Flow& fl, const Stabilisation& st, const StepParameters& sp, const MeanPenalty<T>& m,
                      double h) {
  // the speed of the mean velocity: its integral is polynomial, so splitting a piece at collinear
  // vertices (a solid's outline) changes nothing
  const T mean_u[2] = {m.u[0] / m.length, m.u[1] / m.length};
  const T phi = fl.mu + fl.rho * speed(mean_u) * (h / 6) + sp.sigma(fl.rho) * h * h / 12;
  return phi * (st.nitsche / h) / m.length;
}

template <class T>
void mean_penalty_terms(const Flow& fl, const Stabilisation& st, const StepParameters& sp, const MeanPenalty<T>& m,
                        double h, T* R) {
  if (m.length <= 0) return;
  const T f = mean_penalty_factor(fl, st, sp, m, h);
  for (int a = 0; a < 4; ++a)
    for (int k = 0; k < 2; ++k) R[3 * a + k] += f * m.N[a] * m.du[k];
}

// The poro layer's data at an fpi point: the skeleton velocity v_s, the seepage phi (v - v_s), the
// Beavers-Joseph coefficient kappa, and the tangential reference (v_s + seepage, or v_s alone
// under the Saffman simplification).
struct PorousData {
  Vec2 vs = Vec2::Zero(), seepage = Vec2::Zero();
  double kappa = 0;
  bool saffman = false;
  double nitsche_tangential = 10;  // 1/gamma_t
  double robin = 0;                // the layer's Robin weight beta: its anchor goes with the pressure
};

// The two conditions of eq:w_fpi at a point, and their Nitsche weights: the normal mismatch
// r_n = (u - v_s - seepage) . n (eq:fpi_massb), the Beavers-Joseph mismatch
// r_t = (u - w_t) . t + kappa (sigma n) . t (eq:fpi_bj), the normal penalty phi/(gamma_n h) and
// the tangential factors gamma_t h / (kappa mu + gamma_t h) (adjoint) and mu / (kappa mu +
// gamma_t h) (penalty).
template <class T>
struct FpiTerms {
  T sn[2], rn, rt, pen_n;
  double t[2], adj_t, pen_t;
};

template <class T>
FpiTerms<T> fpi_terms(const Flow& fl, const Stabilisation& st, const StepParameters& sp, const Fields<T>& F,
                      const Vec2& n, const PorousData& pd, double h) {
  FpiTerms<T> e;
  for (int i = 0; i < 2; ++i) {
    e.sn[i] = -F.p * n[i];
    for (int j = 0; j < 2; ++j) e.sn[i] += fl.mu * (F.g[i][j] + F.g[j][i]) * n[j];
  }
  e.t[0] = -n.y(), e.t[1] = n.x();
  const Vec2 wn = pd.vs + pd.seepage, wt = pd.saffman ? pd.vs : wn;
  e.rn = (F.u[0] - wn.x()) * n.x() + (F.u[1] - wn.y()) * n.y();
  e.rt = (F.u[0] - wt.x()) * e.t[0] + (F.u[1] - wt.y()) * e.t[1] + pd.kappa * (e.sn[0] * e.t[0] + e.sn[1] * e.t[1]);
  const double sigma = sp.sigma(fl.rho);
  const T phi = fl.mu + fl.rho * speed(F.u) * (h / 6) + sigma * h * h / 12;
  e.pen_n = phi * (st.nitsche / h);
  const double gamma_t_h = h / pd.nitsche_tangential;
  e.adj_t = gamma_t_h / (pd.kappa * fl.mu + gamma_t_h);
  e.pen_t = fl.mu / (pd.kappa * fl.mu + gamma_t_h);
  return e;
}

// Nitsche terms of eq:w_fpi (the fluid's test functions) at one point of a poro layer's boundary,
// n out of the fluid:
//   -<v, sigma n> + <2 mu eps(v) n, r_n n> + pen_n <v, r_n n> - <q, r_n>
//   + adj_t <2 mu eps(v) n, r_t t> + pen_t <v, r_t t>.
// kappa -> 0 gives the no-slip Nitsche terms of eq:w_fsi (with mu / (gamma_t h) tangentially);
// kappa -> infinity a free-slip wall.
template <class T>
void fpi_point(const Flow& fl, const Stabilisation& st, const StepParameters& sp, const T* x, const BoxShape& s,
               const Vec2& n, const PorousData& pd, double h, double w, T* R) {
  const Fields<T> F = fields(x, s);
  const FpiTerms<T> e = fpi_terms(fl, st, sp, F, n, pd, h);
  for (int a = 0; a < 4; ++a) {
    const double dNn = s.dN[a][0] * n.x() + s.dN[a][1] * n.y();
    const double dNt = s.dN[a][0] * e.t[0] + s.dN[a][1] * e.t[1];
    for (int k = 0; k < 2; ++k) {
      // (2 mu eps(N e_k) n) . m = mu (m_k dN/dn + n_k grad N . m) for m = n and m = t
      const double eps_nn = 2 * fl.mu * n[k] * dNn;
      const double eps_nt = fl.mu * (e.t[k] * dNn + n[k] * dNt);
      R[3 * a + k] += w * (-s.N[a] * e.sn[k] + st.nitsche_adjoint * (eps_nn * e.rn + e.adj_t * eps_nt * e.rt) +
                           e.pen_n * s.N[a] * n[k] * e.rn + e.pen_t * s.N[a] * e.t[k] * e.rt);
    }
    R[3 * a + 2] -= (w * s.N[a]) * e.rn;
  }
}

// What the fluid exerts on the poro layer at an fpi point (per unit length), the poro test
// functions' share of eq:w_fpi: on the skeleton (the whole mixture) -sigma n + pen_n r_n n +
// pen_t r_t t, on the fluid phase (its pressure condition eq:fpi_dyneqp) -(n . sigma n) n +
// pen_n r_n n.
struct PorousTraction {
  Vec2 skeleton, fluid;
};
inline PorousTraction porous_traction(const Flow& fl, const Stabilisation& st, const StepParameters& sp,
                                      const double* x, const BoxShape& s, const Vec2& n, const PorousData& pd,
                                      double h) {
  const Fields<double> F = fields(x, s);
  const FpiTerms<double> e = fpi_terms(fl, st, sp, F, n, pd, h);
  const double snn = e.sn[0] * n.x() + e.sn[1] * n.y();
  PorousTraction out;
  for (int i = 0; i < 2; ++i) {
    out.skeleton[i] = -e.sn[i] + e.pen_n * e.rn * n[i] + e.pen_t * e.rt * e.t[i];
    out.fluid[i] = (-snn + e.pen_n * e.rn) * n[i];
  }
  // The Robin anchor of the layer's pressure condition, beta (u - v_s) . n n: the layer adds
  // -beta (w . n) n itself, so at the fixed point (mass balance) the two cancel.
  const double un = (F.u[0] - pd.vs.x()) * n.x() + (F.u[1] - pd.vs.y()) * n.y();
  for (int i = 0; i < 2; ++i) out.fluid[i] += pd.robin * un * n[i];
  return out;
}

// The force the fluid exerts on the body at a Nitsche point: the variationally consistent
// traction -sigma n times the weight w plus phi/(gamma h) (u - g) times w_pen (n out of the
// fluid); the weights are those of nitsche_point, so that the forces sum to the residual's.
inline Vec2 body_traction(const Flow& fl, const Stabilisation& st, const StepParameters& sp, const double* x,
                          const BoxShape& s, const Vec2& n, const double* g, double h, double w, double w_pen) {
  const Fields<double> F = fields(x, s);
  const double sigma = sp.sigma(fl.rho);
  const double phi = fl.mu + fl.rho * speed(F.u) * (h / 6) + sigma * h * h / 12;
  Vec2 t;
  for (int i = 0; i < 2; ++i) {
    double sn = -F.p * n[i];
    for (int j = 0; j < 2; ++j) sn += fl.mu * (F.g[i][j] + F.g[j][i]) * n[j];
    t[i] = -w * sn + w_pen * phi * (st.nitsche / h) * (F.u[i] - g[i]);
  }
  return t;
}

// Outer boundary point with unit outward normal n: prescribed traction t (-<v, t>), or the
// "do nothing" condition mu grad(u) n - p n = 0 of the gradient form (-<v, mu grad(u)^T n>).
template <class T>
void outer_point(const Flow& fl, const T* x, const BoxShape& s, const Vec2& n, const double* t, bool do_nothing,
                 double w, T* R) {
  const Fields<T> F = fields(x, s);
  for (int a = 0; a < 4; ++a)
    for (int i = 0; i < 2; ++i) {
      T r = T(-t[i]);
      if (do_nothing) r -= fl.mu * (F.g[0][i] * n.x() + F.g[1][i] * n.y());
      R[3 * a + i] += (w * s.N[a]) * r;
    }
}

}  // namespace asperity::fluid::kernels
