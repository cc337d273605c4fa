#pragma once
// Element kernels of the solid at one quadrature point: pure functions of shape gradients, the
// deformation and the material response, adding into local (8-dof) vectors and matrices.
// Local dof order: 2 * a + i (node a, component i).
#include <Eigen/Dense>
#include <cmath>

#include "solid_solver/plane_model.hpp"

namespace asperity::solid::kernels {

using Grads = Eigen::Matrix<double, 2, 4>;  // column a = grad N_a (reference configuration)
using Values = Eigen::Matrix<double, 4, 1>;
using Nodal = Eigen::Matrix<double, 2, 4>;  // column a = vector at node a
using LocalVec = Eigen::Matrix<double, 8, 1>;
using LocalMat = Eigen::Matrix<double, 8, 8, Eigen::RowMajor>;

// H = grad u = F - I: the laws take H, so that a small strain keeps its digits.
inline Mat2 displacement_gradient(const Nodal& U, const Grads& dN) { return U * dN.transpose(); }
inline Mat2 deformation_gradient(const Nodal& U, const Grads& dN) {
  return Mat2::Identity() + displacement_gradient(U, dN);
}
// det(I + H) - 1 without the cancellation of det F - 1.
inline double det_minus_one(const Mat2& H) { return H.trace() + H.determinant(); }

// The F-bar gradient s F, s = sqrt(J0 / J) (J0 at the cell centre), as a displacement gradient
// s H + (s - 1) I with s - 1 from the logarithms (no cancellation at small strain).
struct FbarGradient {
  Mat2 H;
  double s;
};
inline FbarGradient fbar_gradient(const Mat2& H, double J0_minus_one) {
  const double s_minus_one = std::expm1(0.5 * (std::log1p(J0_minus_one) - std::log1p(det_minus_one(H))));
  return {(1 + s_minus_one) * H + s_minus_one * Mat2::Identity(), 1 + s_minus_one};
}

// Standard displacement element: R_ai += P_iJ N_a,J; K_ai,bk += A_iJkL N_a,J N_b,L (times w).
inline void internal_force(const Grads& dN, const Response2& r, double w, LocalVec& R, LocalMat* K) {
  const Eigen::Matrix<double, 2, 4> PdN = r.P * dN;  // column a = P grad N_a
  for (int a = 0; a < 4; ++a) R.segment<2>(2 * a) += w * PdN.col(a);
  if (!K) return;
  for (int a = 0; a < 4; ++a) {
    // B(i, 2k+L) = sum_J A(2i+J, 2k+L) N_a,J
    Eigen::Matrix<double, 2, 4> B;
    for (int i = 0; i < 2; ++i) B.row(i) = dN(0, a) * r.A.row(2 * i) + dN(1, a) * r.A.row(2 * i + 1);
    for (int b = 0; b < 4; ++b)
      for (int i = 0; i < 2; ++i)
        for (int k = 0; k < 2; ++k)
          (*K)(2 * a + i, 2 * b + k) += w * (B(i, 2 * k) * dN(0, b) + B(i, 2 * k + 1) * dN(1, b));
  }
}

// Variational F-bar (plane strain): energy psi(Fbar), Fbar = s F, s = (J0 / J)^(1/2), J0 the
// Jacobian at the cell centre. `r` is the response at Fbar. dN0/F0 are centre quantities.
// Residual:  R_a = w [ s P dN_a + (s/2) (P:F) (g0_a - g_a) ],  g_a = F^-T dN_a, g0_a = F0^-T dN0_a.
// The tangent is the exact second variation (docs/solid.md).
inline void fbar_internal_force(const Grads& dN, const Grads& dN0, const Mat2& F, const Mat2& F0, double s,
                                const Response2& r, double w, LocalVec& R, LocalMat* K) {
  const Eigen::Matrix<double, 2, 4> p = r.P * dN;
  const Eigen::Matrix<double, 2, 4> g = F.inverse().transpose() * dN;
  const Eigen::Matrix<double, 2, 4> g0 = F0.inverse().transpose() * dN0;
  const Eigen::Matrix<double, 2, 4> h = g0 - g;
  const double beta = (r.P.array() * F.array()).sum();
  for (int a = 0; a < 4; ++a) R.segment<2>(2 * a) += w * (s * p.col(a) + 0.5 * s * beta * h.col(a));
  if (!K) return;
  // D_ai = s e_i (x) dN_a + (s/2) h_a[i] F, as 4-vectors (index 2m + n); AD = A * D_ai
  Eigen::Matrix<double, 4, 8> D, AD;
  for (int a = 0; a < 4; ++a)
    for (int i = 0; i < 2; ++i) {
      Eigen::Vector4d d;
      for (int m = 0; m < 2; ++m)
        for (int n = 0; n < 2; ++n) d(2 * m + n) = (m == i ? s * dN(n, a) : 0.0) + 0.5 * s * h(i, a) * F(m, n);
      D.col(2 * a + i) = d;
    }
  AD = r.A * D;
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b)
      for (int i = 0; i < 2; ++i)
        for (int k = 0; k < 2; ++k) {
          double v = D.col(2 * a + i).dot(AD.col(2 * b + k)) + 0.5 * s * p(i, a) * h(k, b) +
                     0.5 * s * h(i, a) * p(k, b) + 0.25 * beta * s * h(i, a) * h(k, b) +
                     0.5 * beta * s * (g(i, b) * g(k, a) - g0(i, b) * g0(k, a));
          (*K)(2 * a + i, 2 * b + k) += w * v;
        }
}

// Consistent mass: M_ab = rho N_a N_b w, identity in components. Adds M * dv to R and m * M to K.
inline void inertia(const Values& N, double rho_w, const Nodal& dv, double m, LocalVec& R, LocalMat* K) {
  const Eigen::Vector2d v = dv * N;  // dv interpolated at the point
  for (int a = 0; a < 4; ++a) {
    R.segment<2>(2 * a) += rho_w * N[a] * v;
    if (!K) continue;
    for (int b = 0; b < 4; ++b) {
      double mab = m * rho_w * N[a] * N[b];
      (*K)(2 * a, 2 * b) += mab;
      (*K)(2 * a + 1, 2 * b + 1) += mab;
    }
  }
}

// Dead volume load: R_ai -= N_a b_i w.
inline void volume_load(const Values& N, const Eigen::Vector2d& b, double w, LocalVec& R) {
  for (int a = 0; a < 4; ++a) R.segment<2>(2 * a) -= w * N[a] * b;
}

}  // namespace asperity::solid::kernels
