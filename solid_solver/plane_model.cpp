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

// The 3D displacement gradient of an in-plane one and the thickness stretch F33 = 1 + h33.
Mat3 embed(const Mat2& H, double h33) {
  Mat3 H3 = Mat3::Zero();
  H3.topLeftCorner<2, 2>() = H;
  H3(2, 2) = h33;
  return H3;
}

class PlaneStrain final : public PlaneModel {
 public:
  explicit PlaneStrain(std::shared_ptr<const Material> m) : PlaneModel(std::move(m)) {}
  void evaluate(const Mat2& H, bool with_tangent, Response2& out) const override {
    Response3 r3;
    material_->evaluate(embed(H, 0.0), with_tangent, r3);
    reduce(r3, with_tangent, out);
    out.F33 = 1;
    out.P33 = r3.P(2, 2);
  }
  bool plane_stress() const override { return false; }
};

class PlaneStress final : public PlaneModel {
 public:
  explicit PlaneStress(std::shared_ptr<const Material> m) : PlaneModel(std::move(m)) {}
  void evaluate(const Mat2& H, bool with_tangent, Response2& out) const override {
    // Newton on P33(h33) = 0 for h33 = F33 - 1 (so that a small thickness strain keeps its
    // digits), from the incompressible guess F33 = 1 / det F clipped to a sane range;
    // dP33/dF33 = A(8, 8) > 0 for the laws used here.
    const double J_minus_one = H.trace() + H.determinant();
    double h33 = std::clamp(-J_minus_one / (1 + J_minus_one), -0.8, 4.0);
    Response3 r3;
    for (int it = 0;; ++it) {
      material_->evaluate(embed(H, h33), true, r3);
      double step = r3.P(2, 2) / r3.A(8, 8);
      double next = h33 - step;
      if (next <= -1) next = 0.5 * h33 - 0.5;  // keep F33 > 0
      bool done = std::abs(step) <= 1e-14 * std::abs(1 + h33) || std::abs(r3.P(2, 2)) < 1e-300;
      h33 = next;
      if (done) break;
      if (it > 50 || !std::isfinite(h33)) throw PlaneStressFailure{1 + h33};
    }
    material_->evaluate(embed(H, h33), with_tangent, r3);
    reduce(r3, false, out);
    out.F33 = 1 + h33;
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
