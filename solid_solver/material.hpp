#pragma once
// Hyperelastic laws in 3D: first Piola-Kirchhoff stress P(F), its tangent A = dP/dF and the
// strain energy density psi. Index convention: A(3*i + J, 3*k + L) = dP_iJ / dF_kL.
#include <Eigen/Dense>
#include <memory>
#include <string>

namespace asperity::solid {

using Mat3 = Eigen::Matrix3d;
using Tangent3 = Eigen::Matrix<double, 9, 9>;

struct Response3 {
  Mat3 P;
  Tangent3 A;
  double psi;
};

// det(I + H) - 1 from the invariants of H, without the cancellation of det(F) - 1.
double det_minus_one(const Mat3& H);

class Material {
 public:
  virtual ~Material() = default;
  // At the displacement gradient H = F - I (precondition: det F > 0; callers check and name the
  // element). The laws form their strains from H: built from F, C - I or F - F^-T lose the
  // digits of a small strain (a strain of 1e-7 kept 9 of 16), and Newton stalled at that floor.
  virtual void evaluate(const Mat3& H, bool with_tangent, Response3& out) const = 0;
  // Small-strain Lame parameters, for stabilisation scales and reports.
  virtual double shear_modulus() const = 0;
  virtual double lame_lambda() const = 0;
};

struct ElasticConstants {
  double E, nu;
  double mu() const { return E / (2 * (1 + nu)); }
  double lambda() const { return E * nu / ((1 + nu) * (1 - 2 * nu)); }
};

// The paper's Neo-Hookean law (ex1:strainenergys):
//   psi = c (tr C - 3) + c / beta (J^(-2 beta) - 1),  c = E / (4 (1 + nu)), beta = nu / (1 - 2 nu),
// with the beta -> 0 limit psi = c (tr C - 3) - 2 c ln J for nu = 0.
std::unique_ptr<Material> make_neo_hookean(ElasticConstants k);
// St. Venant-Kirchhoff: S = lambda tr(E) I + 2 mu E, E = (C - I) / 2 = (H + H^T + H^T H) / 2.
std::unique_ptr<Material> make_saint_venant_kirchhoff(ElasticConstants k);
std::unique_ptr<Material> make_material(const std::string& model, ElasticConstants k);

}  // namespace asperity::solid
