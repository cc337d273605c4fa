#include "solid_solver/plane_model.hpp"

#include <algorithm>
#include <cmath>

namespace asperity::solid {
namespace {

void reduce(const Response3& r3, bool with_tangent, Response2& out) {
  out.P = r3.P.topLeftCorner<2, 2>();
  out.psi = r3.psi;
  if (!with_tangent) return;
  for (int i = 0; i < 2; ++i)
    for (int J = 0; J < 2; ++J)
      for (int k = 0; k < 2; ++k)
        for (int L = 0; L < 2; ++L) out.A(2 * i + J, 2 * k + L) = r3.A(3 * i + J, 3 * k + L);
}

Mat3 embed(const Mat2& F, double F33) {
  Mat3 F3 = Mat3::Zero();
  F3.topLeftCorner<2, 2>() = F;
  F3(2, 2) = F33;
  return F3;
}

class PlaneStrain final : public PlaneModel {
 public:
  explicit PlaneStrain(std::shared_ptr<const Material> m) : PlaneModel(std::move(m)) {}
  void evaluate(const Mat2& F, bool with_tangent, Response2& out) const override {
    Response3 r3;
    material_->evaluate(embed(F, 1.0), with_tangent, r3);
    reduce(r3, with_tangent, out);
    out.F33 = 1;
    out.P33 = r3.P(2, 2);
  }
  bool plane_stress() const override { return false; }
};

class PlaneStress final : public PlaneModel {
 public:
  explicit PlaneStress(std::shared_ptr<const Material> m) : PlaneModel(std::move(m)) {}
  void evaluate(const Mat2& F, bool with_tangent, Response2& out) const override {
    // Newton on P33(F33) = 0, from the incompressible guess F33 = 1 / det F clipped to a sane
    // range; dP33/dF33 = A(8, 8) > 0 for the laws used here.
    double F33 = std::clamp(1.0 / F.determinant(), 0.2, 5.0);
    Response3 r3;
    for (int it = 0;; ++it) {
      material_->evaluate(embed(F, F33), true, r3);
      double step = r3.P(2, 2) / r3.A(8, 8);
      double next = F33 - step;
      if (next <= 0) next = 0.5 * F33;  // keep J > 0
      bool done = std::abs(step) <= 1e-14 * std::abs(F33) || std::abs(r3.P(2, 2)) < 1e-300;
      F33 = next;
      if (done) break;
      if (it > 50 || !std::isfinite(F33)) throw PlaneStressFailure{F33};
    }
    material_->evaluate(embed(F, F33), with_tangent, r3);
    reduce(r3, false, out);
    out.F33 = F33;
    out.P33 = 0;
    if (!with_tangent) return;
    // Condense the out-of-plane stretch: dF33/dF_kL = -A_33kL / A_3333.
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) {
        int ia = 3 * (a / 2) + a % 2, ib = 3 * (b / 2) + b % 2;
        out.A(a, b) = r3.A(ia, ib) - r3.A(ia, 8) * r3.A(8, ib) / r3.A(8, 8);
      }
  }
  bool plane_stress() const override { return true; }
};

}  // namespace

std::unique_ptr<PlaneModel> make_plane_strain(std::shared_ptr<const Material> m) {
  return std::make_unique<PlaneStrain>(std::move(m));
}
std::unique_ptr<PlaneModel> make_plane_stress(std::shared_ptr<const Material> m) {
  return std::make_unique<PlaneStress>(std::move(m));
}

}  // namespace asperity::solid
