#pragma once
// 2D segment-to-segment dual mortar contact (Popp et al. 2010, 2013), frictionless.
//
// Slave surface: where the normal Lagrange multiplier lambda_j (nodal, >= 0 in compression) lives,
// interpolated with dual shape functions Phi_j (biorthogonal to the standard N_j on every slave
// segment). The test functions of the constraint are the standard N_j (Petrov-Galerkin, Popp
// 2013). Per slave node j, over the mortar segments (slave segments overlapped by the projection
// of master segments along the slave's averaged nodal normals):
//   D_j     = int N_j ds                      (diagonal, from biorthogonality)
//   M_jk    = int Phi_j N^m_k ds              (master node k)
//   g_j     = int N_j (x_m - x_s) . n ds      (weighted gap; >= 0 when apart)
// Contact forces: slave node j: -D_j lambda_j n_j; master node k: sum_j M_jk lambda_j n_j, so the
// two bodies' forces balance whenever sum_k M_jk = D_j (full projection).
// Complementarity of eq:w_KKT: C = (lambda - f_n) - max(0, (lambda - f_n) - c_n g).
#include <Eigen/Dense>

#include <array>
#include <map>
#include <vector>

namespace asperity::contact {

using Vec2 = Eigen::Vector2d;

// A surface in its current configuration; segments are oriented so that the body lies to their
// left (outward normal (t_y, -t_x)), as solid_solver's interface meshes are.
struct Surface {
  std::vector<Vec2> x;
  std::vector<std::array<int, 2>> segments;
};

// Unit outward normals at the nodes, averaged over the adjacent segments by length.
std::vector<Vec2> nodal_normals(const Surface& s);

struct MortarCoupling {
  std::vector<Vec2> normal;              // per slave node
  std::vector<double> D, gap;            // per slave node
  std::vector<std::map<int, double>> M;  // per slave node: master node -> value
  std::vector<char> projected;           // slave node has any mortar segment
  // For linearising the weighted gap (standard test functions): g_j ~ n_j . (sum_k Mt_jk x_k -
  // sum_l Dt_jl x_l) with Mt_jk = int N_j N^m_k, Dt_jl = int N_j N_l.
  std::vector<std::map<int, double>> Mt, Dt;
};

// `search_distance`: master segments farther than this from a slave segment are not considered.
MortarCoupling mortar_coupling(const Surface& slave, const Surface& master, double search_distance,
                               int gauss_points = 5);

// Nodal contact forces (2 per node) for normal multipliers lambda (per slave node).
void contact_forces(const MortarCoupling& mc, const std::vector<double>& lambda, std::vector<double>& slave_forces,
                    std::vector<double>& master_forces, int master_nodes);

// The complementarity update of the multipliers: lambda <- f_n + max(0, lambda - f_n - c_n g);
// returns the number of nodes whose active state changed. `active` is updated.
int update_multipliers(const MortarCoupling& mc, double c_n, const std::vector<double>& f_n,
                       std::vector<double>& lambda, std::vector<char>& active);

// The pore-pressure offset of eq:w_KKT, the f^j formula after it: per slave node
//   f^j = int_{active} N^j p n ds / int N^j ds,   f_n^j = f^j . n_j,
// with p the layer's nodal pore pressure interpolated along the slave surface and "active" the
// part of the surface in contact: the nodal flags interpolated linearly along each segment (the
// same weight the layer gives its no-outflow terms, PoroField::cell_parts), so f^j is non-zero
// only at nodes next to contacting segments. Exact (2-point Gauss for the cubic integrand).
std::vector<double> pore_pressure_offset(const Surface& slave, const std::vector<Vec2>& nodal_normal,
                                         const std::vector<double>& pressure, const std::vector<char>& active);

// Index pair of two non-adjacent segments of `s` that intersect, or {-1, -1}.
std::array<int, 2> self_intersection(const Surface& s);

// C(lambda, g) of eq:w_KKT.
inline double complementarity(double lambda, double f_n, double g, double c_n) {
  return (lambda - f_n) - std::max(0.0, (lambda - f_n) - c_n * g);
}

}  // namespace asperity::contact
