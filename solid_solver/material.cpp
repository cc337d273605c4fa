#include "solid_solver/material.hpp"

#include <cmath>
#include <stdexcept>

namespace asperity::solid {
namespace {

class NeoHookean final : public Material {
 public:
  explicit NeoHookean(ElasticConstants k) : k_(k), c_(k.E / (4 * (1 + k.nu))), beta_(k.nu / (1 - 2 * k.nu)) {}

  void evaluate(const Mat3& H, bool with_tangent, Response3& out) const override {
    const Mat3 F = Mat3::Identity() + H;
    const double log_J = std::log1p(det_minus_one(H));
    const Mat3 Finv = F.inverse();
    const Mat3 FinvT = Finv.transpose();
    const double Jm2b = beta_ == 0 ? 1.0 : std::exp(-2 * beta_ * log_J);
    const double Jm2b_minus_one = beta_ == 0 ? 0.0 : std::expm1(-2 * beta_ * log_J);
    // F - J^(-2b) F^-T = H + (1 - J^(-2b)) I + J^(-2b) F^-T H^T, since I - F^-T = F^-T H^T
    out.P = 2 * c_ * (H - Jm2b_minus_one * Mat3::Identity() + Jm2b * FinvT * H.transpose());
    const double trC_minus_3 = 2 * H.trace() + H.squaredNorm();
    out.psi = c_ * trC_minus_3 + (beta_ == 0 ? -2 * c_ * log_J : c_ / beta_ * Jm2b_minus_one);
    if (!with_tangent) return;
    // A_iJkL = 2c d_ik d_JL + 2c J^(-2b) [2b Finv^T_iJ Finv^T_kL + Finv_Li Finv_Jk]
    const double a = 2 * c_ * Jm2b;
    for (int i = 0; i < 3; ++i)
      for (int J_ = 0; J_ < 3; ++J_)
        for (int k = 0; k < 3; ++k)
          for (int L = 0; L < 3; ++L)
            out.A(3 * i + J_, 3 * k + L) = (i == k && J_ == L ? 2 * c_ : 0.0) +
                                           a * (2 * beta_ * FinvT(i, J_) * FinvT(k, L) + Finv(L, i) * Finv(J_, k));
  }
  double shear_modulus() const override { return k_.mu(); }
  double lame_lambda() const override { return k_.lambda(); }

 private:
  ElasticConstants k_;
  double c_, beta_;
};

class SaintVenantKirchhoff final : public Material {
 public:
  explicit SaintVenantKirchhoff(ElasticConstants k) : k_(k), mu_(k.mu()), lambda_(k.lambda()) {}

  void evaluate(const Mat3& H, bool with_tangent, Response3& out) const override {
    const Mat3 F = Mat3::Identity() + H;
    const Mat3 E = 0.5 * (H + H.transpose() + H.transpose() * H);
    const double trE = E.trace();
    const Mat3 S = lambda_ * trE * Mat3::Identity() + 2 * mu_ * E;
    out.P = S + H * S;
    out.psi = 0.5 * lambda_ * trE * trE + mu_ * E.squaredNorm();
    if (!with_tangent) return;
    // A_iJkL = d_ik S_JL + F_iM C_MJNL F_kN,  C = lambda I x I + 2 mu I_sym
    for (int i = 0; i < 3; ++i)
      for (int J_ = 0; J_ < 3; ++J_)
        for (int k = 0; k < 3; ++k)
          for (int L = 0; L < 3; ++L) {
            double v = (i == k ? S(J_, L) : 0.0) + lambda_ * F(i, J_) * F(k, L) +
                       mu_ * (F(i, L) * F(k, J_) + (F.row(i).dot(F.row(k))) * (J_ == L ? 1 : 0));
            out.A(3 * i + J_, 3 * k + L) = v;
          }
  }
  double shear_modulus() const override { return mu_; }
  double lame_lambda() const override { return lambda_; }

 private:
  ElasticConstants k_;
  double mu_, lambda_;
};

}  // namespace

double det_minus_one(const Mat3& H) {
  const double tr = H.trace();
  return tr + 0.5 * (tr * tr - (H * H).trace()) + H.determinant();
}

std::unique_ptr<Material> make_neo_hookean(ElasticConstants k) { return std::make_unique<NeoHookean>(k); }
std::unique_ptr<Material> make_saint_venant_kirchhoff(ElasticConstants k) {
  return std::make_unique<SaintVenantKirchhoff>(k);
}
std::unique_ptr<Material> make_material(const std::string& model, ElasticConstants k) {
  if (model == "neo_hookean") return make_neo_hookean(k);
  if (model == "saint_venant_kirchhoff") return make_saint_venant_kirchhoff(k);
  throw std::invalid_argument("unknown material model " + model);
}

}  // namespace asperity::solid
