#pragma once
// Degrees of freedom: n_components per node, node-major (dof = node * nc + component). Dirichlet
// constraints fix a direction of a node's vector: one component, all components, or the normal.
// The constrained system is u = T s + g: s are the free unknowns, g the prescribed part. Axis-
// aligned constraints eliminate dofs outright ("simple" dofs); other directions mix a node's
// components ("mixed" nodes) and go through small per-node bases.
#include <Eigen/Dense>
#include <span>
#include <utility>
#include <vector>

namespace asperity {

class DofMap {
 public:
  DofMap(int n_nodes, int n_components);

  int n_nodes() const { return n_nodes_; }
  int n_components() const { return nc_; }
  int n_dofs() const { return n_nodes_ * nc_; }
  int dof(int node, int component) const { return node * nc_ + component; }

  // Declare constraints (before finalize). Returns an id used to set the value later. A later
  // constraint along the same direction of a node replaces the earlier one.
  int constrain_component(int node, int component, double value = 0);
  int constrain_direction(int node, const Eigen::VectorXd& direction, double value = 0);
  // Make `dof` the same unknown as `master_dof` (a rigid connection: both move together). Only
  // for dofs of nodes without direction constraints; a fixed master fixes `dof` alike.
  void tie(int master_dof, int dof);
  void finalize();

  void set_value(int constraint_id, double value) { values_[size_t(constraint_id)] = value; }
  int n_constraints() const { return int(values_.size()); }
  int n_free() const { return n_free_; }

  // Free index of a simple dof, kFixed for an eliminated dof, kMixed if it belongs to a mixed node.
  static constexpr int kFixed = -1, kMixed = -2;
  int free_index(int dof) const { return free_of_dof_[size_t(dof)]; }
  // Linear combination (free index, coefficient) that makes up physical dof `dof`.
  void dof_terms(int dof, std::vector<std::pair<int, double>>& out) const;

  // u's constrained parts <- prescribed values (free parts kept).
  void apply_constraints(std::span<double> u) const;
  // u += alpha * T s
  void add_free(std::span<double> u, std::span<const double> s, double alpha = 1) const;
  // r_free = T^T r (tied dofs add up)
  void restrict(std::span<const double> r, std::span<double> r_free) const;
  bool is_fixed(int dof) const { return free_of_dof_[size_t(dof)] == kFixed; }

 private:
  struct Constraint {
    int node;
    Eigen::VectorXd direction;  // unit
  };
  struct MixedNode {
    int node;
    Eigen::MatrixXd basis;      // nc x n_free_here, orthonormal, spans the unconstrained part
    std::vector<int> free_ids;  // free index of each basis column
    Eigen::MatrixXd pinv;       // nc x k: maps constraint values to the prescribed part
    std::vector<int> constraint_ids;
  };
  int n_nodes_, nc_, n_free_ = 0;
  bool finalized_ = false;
  std::vector<Constraint> constraints_;
  std::vector<std::pair<int, int>> ties_;  // (master dof, dof)
  std::vector<double> values_;
  std::vector<int> free_of_dof_;
  std::vector<int> fixed_constraint_of_dof_;  // for simple fixed dofs: constraint id, else -1
  std::vector<double> fixed_sign_of_dof_;     // +1 or -1: direction +e_k or -e_k
  std::vector<MixedNode> mixed_;
  std::vector<int> mixed_of_node_;  // index into mixed_ or -1
};

}  // namespace asperity
