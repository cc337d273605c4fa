#pragma once
// 2D reductions of a 3D material. Plane strain: F33 = 1. Plane stress: F33 is solved at each
// quadrature point so that P33 = 0, and the tangent is condensed accordingly.
// Index convention: A(2*i + J, 2*k + L) = dP_iJ / dF_kL for in-plane i, J, k, L.
#include <memory>

#include "solid_solver/material.hpp"

namespace asperity::solid {

using Mat2 = Eigen::Matrix2d;
using Tangent2 = Eigen::Matrix4d;

struct Response2 {
  Mat2 P;
  Tangent2 A;
  double psi;
  double F33 = 1;  // thickness stretch
  double P33 = 0;  // out-of-plane stress (plane strain), 0 for plane stress
};

class PlaneModel {
 public:
  virtual ~PlaneModel() = default;
  // At the in-plane displacement gradient H = F - I (see Material::evaluate).
  virtual void evaluate(const Mat2& H, bool with_tangent, Response2& out) const = 0;
  virtual bool plane_stress() const = 0;
  const Material& material() const { return *material_; }

 protected:
  explicit PlaneModel(std::shared_ptr<const Material> m) : material_(std::move(m)) {}
  std::shared_ptr<const Material> material_;
};

std::unique_ptr<PlaneModel> make_plane_strain(std::shared_ptr<const Material> m);
std::unique_ptr<PlaneModel> make_plane_stress(std::shared_ptr<const Material> m);

// Thrown when the plane-stress condition cannot be met (extreme deformation).
struct PlaneStressFailure {
  double F33;
};

}  // namespace asperity::solid
