#pragma once
// The broker's interface Newton (issue 26, item 1): the contact conditions solved on the bodies'
// linearised answer to the multipliers instead of one complementarity update per iteration.
//
// Each body sends its compliance C = d(x)/d(f) on its contact surface (solid_solver,
// SolidField::interface_compliance) and the broker knows the forces f_used that produced the
// positions x it read. With the mortar operators at x held fixed (forces f_s = B_s lambda,
// f_m = B_m lambda: B_s = -D_j n_j, B_m = M_jk n_j; weighted gaps linearised as in the monolithic
// reference, g ~ g(x) + G_s dx_s + G_m dx_m with G_s = -Dt_jl n_j, G_m = Mt_jk n_j), the gap is
// affine in lambda:
//     g(lambda) = g0 + A lambda,   A = G_s C_s B_s + G_m C_m B_m,
//     g0 = g(x) - G_s C_s f_s,used - G_m C_m f_m,used.
// The complementarity of eq:w_KKT on this model is solved exactly by a primal-dual active-set
// iteration. The fixed point is unchanged: at a converged iterate the model's gap at the
// multipliers read is the true gap, so the model's solution satisfies the true conditions.
#include <Eigen/Dense>

#include <vector>

#include "contact_broker/mortar.hpp"

namespace asperity::contact {

struct CondensedContact {
  Eigen::MatrixXd A;  // d g / d lambda, per slave node
  Eigen::VectorXd g0;
};

// `Cs`, `Cm`: row-major compliances over the surfaces' nodal vectors (2n x 2n); `fs_used`,
// `fm_used`: the nodal forces (2 per node) the bodies solved with to reach the positions `mc`
// was computed at.
CondensedContact condense(const MortarCoupling& mc, const std::vector<double>& Cs, const std::vector<double>& Cm,
                          const std::vector<double>& fs_used, const std::vector<double>& fm_used);

struct ActiveSetSolve {
  int changes = 0;     // nodes whose active state differs from the one given
  int iterations = 0;  // active-set iterations on the model
  bool settled = false;
};

// Solves (lambda - f_n) - max(0, lambda - f_n - c_n g(lambda)) = 0 for the model (unprojected
// nodes inactive, lambda = f_n as in update_multipliers), from `lambda` and `active` as given; both are updated.
ActiveSetSolve solve_condensed(const CondensedContact& model, const MortarCoupling& mc, double c_n,
                               const std::vector<double>& f_n, std::vector<double>& lambda, std::vector<char>& active);

}  // namespace asperity::contact
