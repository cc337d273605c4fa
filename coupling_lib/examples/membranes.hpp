#pragma once
// A linear toy for coupling tests with a known monolithic solution: a chain of membrane patches
// (unit springs on a (nx+1) x m grid plus a weak spring to ground), joined along grid columns.
// Patch 0 is fixed on the left; every interface is split Dirichlet-Neumann: the left patch takes
// the interface force (Neumann) and returns the interface displacement, the right patch takes the
// displacement (Dirichlet) and returns the force. Loads grow with time: f = f0 (1 + t) per node.
#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <functional>
#include <vector>

namespace asperity::coupling::toy {

struct PatchSpec {
  int nx = 4, m = 5;
  double f0 = 1.0;       // load density of this patch
  double ground = 0.05;  // spring to ground (keeps the free last patch well posed)
  bool fixed_left = false, dirichlet_left = false, neumann_right = false;
};

class MembranePatch {
 public:
  explicit MembranePatch(PatchSpec s);
  // Solves for given interface data; returns what the patch writes.
  // left_d: displacement imposed on the left column (dirichlet_left); right_lambda: force on the
  // right column (neumann_right).
  void solve(double t, const Eigen::VectorXd& left_d, const Eigen::VectorXd& right_lambda);
  Eigen::VectorXd right_displacement() const;  // written when neumann_right
  Eigen::VectorXd left_force() const;          // force this patch exerts on its left neighbour
  const PatchSpec& spec() const { return s_; }
  Eigen::VectorXd column_coords(int i) const;                 // interface mesh coordinates (x, y per node)
  const Eigen::VectorXd& displacement() const { return u_; }  // node i * m + j

 private:
  int node(int i, int j) const { return i * s_.m + j; }
  PatchSpec s_;
  Eigen::SparseMatrix<double> K_;
  Eigen::VectorXd u_, f_;
};

// Load of grid row j at time t.
double load(const PatchSpec& s, int j, double t);

// The monolithic solution of the whole chain at time t: displacement of every interface column
// (interface k joins patch k and k+1).
std::vector<Eigen::VectorXd> monolithic_interfaces(const std::vector<PatchSpec>& chain, double t);

}  // namespace asperity::coupling::toy

#include "coupling_lib/core/participant.hpp"

namespace asperity::coupling::toy {

// Names, meshes and data of a chain: participants patch0..patchN-1; interface k (mesh gammaK,
// owned by patch k) carries dK (patch k -> k+1) and lambdaK (patch k+1 -> k). Scheme, tolerances
// and acceleration are left to the caller.
CouplingConfig membrane_chain_config(int patches);
std::vector<PatchSpec> default_chain(int patches, int m = 5);

// Runs patch k's side of the coupling to the end; returns the last interface displacements it
// wrote or read (interface k-1 and k).
struct PatchResult {
  std::vector<std::pair<int, Eigen::VectorXd>> interfaces;  // (interface index, displacement)
};
// `on_window(patch, t)` is called after every converged window (e.g. to write fields).
PatchResult run_membrane_participant(int k, const std::vector<PatchSpec>& chain, Participant& p,
                                     const std::function<void(const MembranePatch&, double)>& on_window = nullptr);

}  // namespace asperity::coupling::toy
