#pragma once
// The broker's interface Newton (issue 26, item 1): the contact conditions solved on the bodies'
// linearised answer to the multipliers instead of one complementarity update per iteration.
//
// Each body sends its compliance C = d(x)/d(f) on its contact surface (solid_solver,
// SolidField::interface_compliance) and the broker knows the forces f_used that produced the
// positions x it read. With the mortar operators at x held fixed (forces f_s = B_s lambda,
// f_m = B_m lambda; weighted gaps linearised as in the monolithic reference,
// g_j ~ g_j(x) + n_j . (sum_k Mt_jk dx_m,k - sum_l Dt_jl dx_s,l)), the gap is affine in lambda:
//     g(lambda) = g0 + A lambda,   A = G_m C_m B_m - G_s C_s B_s,
//     g0 = g(x) - G_m C_m f_m,used + G_s C_s f_s,used.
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
