#include "fem/dof_map.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace asperity {

DofMap::DofMap(int n_nodes, int n_components) : n_nodes_(n_nodes), nc_(n_components) {}

int DofMap::constrain_component(int node, int component, double value) {
  Eigen::VectorXd d = Eigen::VectorXd::Zero(nc_);
  d[component] = 1;
  return constrain_direction(node, d, value);
}

int DofMap::constrain_direction(int node, const Eigen::VectorXd& direction, double value) {
  if (finalized_) throw std::logic_error("DofMap: constraints added after finalize()");
  double n = direction.norm();
  if (!(n > 0)) throw std::logic_error("DofMap: zero constraint direction");
  constraints_.push_back({node, direction / n});
  values_.push_back(value);
  return int(values_.size()) - 1;
}

void DofMap::tie(int master_dof, int dof) {
  if (finalized_) throw std::logic_error("DofMap: tie added after finalize()");
  if (master_dof != dof) ties_.emplace_back(master_dof, dof);
}

void DofMap::finalize() {
  finalized_ = true;
  std::vector<char> tied(size_t(n_dofs()), 0);
  for (auto [m, d] : ties_) tied[size_t(d)] = 1;
  std::vector<std::vector<int>> of_node{size_t(n_nodes_)};
  for (size_t i = 0; i < constraints_.size(); ++i) of_node[size_t(constraints_[i].node)].push_back(int(i));
  free_of_dof_.assign(size_t(n_dofs()), 0);
  fixed_constraint_of_dof_.assign(size_t(n_dofs()), -1);
  fixed_sign_of_dof_.assign(size_t(n_dofs()), 1.0);
  mixed_of_node_.assign(size_t(n_nodes_), -1);
  n_free_ = 0;
  for (int node = 0; node < n_nodes_; ++node) {
    // Later constraints along the same direction replace earlier ones.
    std::vector<int> ids;
    for (int id : of_node[size_t(node)]) {
      bool replaced = false;
      for (int& kept : ids)
        if (std::abs(std::abs(constraints_[size_t(kept)].direction.dot(constraints_[size_t(id)].direction)) - 1) <
            1e-12)
          kept = id, replaced = true;
      if (!replaced) ids.push_back(id);
    }
    bool axis_aligned = true;
    for (int id : ids) {
      const auto& d = constraints_[size_t(id)].direction;
      Eigen::Index k;
      if (std::abs(d.cwiseAbs().maxCoeff(&k) - 1) > 1e-12) axis_aligned = false;
    }
    if (axis_aligned) {
      for (int id : ids) {
        Eigen::Index k;
        constraints_[size_t(id)].direction.cwiseAbs().maxCoeff(&k);
        fixed_constraint_of_dof_[size_t(dof(node, int(k)))] = id;
        fixed_sign_of_dof_[size_t(dof(node, int(k)))] = std::copysign(1.0, constraints_[size_t(id)].direction[k]);
        free_of_dof_[size_t(dof(node, int(k)))] = kFixed;
      }
      for (int c = 0; c < nc_; ++c) {
        size_t k = size_t(dof(node, c));
        if (free_of_dof_[k] != kFixed && !tied[k]) free_of_dof_[k] = n_free_++;
      }
      continue;
    }
    Eigen::MatrixXd N(Eigen::Index(ids.size()), nc_);
    for (size_t i = 0; i < ids.size(); ++i) N.row(Eigen::Index(i)) = constraints_[size_t(ids[i])].direction.transpose();
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(N, Eigen::ComputeFullV);
    int rank = 0;
    for (Eigen::Index i = 0; i < svd.singularValues().size(); ++i)
      if (svd.singularValues()[i] > 1e-10) ++rank;
    MixedNode m;
    m.node = node;
    m.basis = svd.matrixV().rightCols(nc_ - rank);
    m.pinv = N.completeOrthogonalDecomposition().pseudoInverse();
    m.constraint_ids = ids;
    for (int c = 0; c < nc_; ++c) free_of_dof_[size_t(dof(node, c))] = kMixed;
    for (int j = 0; j < nc_ - rank; ++j) m.free_ids.push_back(n_free_++);
    mixed_of_node_[size_t(node)] = int(mixed_.size());
    mixed_.push_back(std::move(m));
  }
  // Tied dofs take their master's unknown (masters resolved through chains of ties).
  std::vector<char> done(ties_.size(), 0);
  for (size_t pass = 0; pass <= ties_.size(); ++pass) {
    bool changed = false;
    for (size_t k = 0; k < ties_.size(); ++k) {
      auto [m, d] = ties_[k];
      if (done[k] || tied[size_t(m)]) continue;  // master still waiting for its own master
      done[k] = 1;
      if (free_of_dof_[size_t(m)] == kMixed || free_of_dof_[size_t(d)] == kMixed ||
          fixed_constraint_of_dof_[size_t(d)] >= 0)
        throw std::logic_error("DofMap: a tie involves a node with a direction constraint");
      free_of_dof_[size_t(d)] = free_of_dof_[size_t(m)];
      fixed_constraint_of_dof_[size_t(d)] = fixed_constraint_of_dof_[size_t(m)];
      fixed_sign_of_dof_[size_t(d)] = fixed_sign_of_dof_[size_t(m)];
      tied[size_t(d)] = 0;
      changed = true;
    }
    if (!changed) break;
  }
  for (char t : tied)
    if (t) throw std::logic_error("DofMap: circular ties");
}

void DofMap::dof_terms(int d, std::vector<std::pair<int, double>>& out) const {
  out.clear();
  int f = free_of_dof_[size_t(d)];
  if (f >= 0) {
    out.emplace_back(f, 1.0);
  } else if (f == kMixed) {
    const MixedNode& m = mixed_[size_t(mixed_of_node_[size_t(d / nc_)])];
    int c = d % nc_;
    for (size_t j = 0; j < m.free_ids.size(); ++j)
      if (m.basis(c, Eigen::Index(j)) != 0) out.emplace_back(m.free_ids[j], m.basis(c, Eigen::Index(j)));
  }
}

void DofMap::apply_constraints(std::span<double> u) const {
  for (int d = 0; d < n_dofs(); ++d) {
    int id = fixed_constraint_of_dof_[size_t(d)];
    if (id >= 0) u[size_t(d)] = fixed_sign_of_dof_[size_t(d)] * values_[size_t(id)];
  }
  for (const MixedNode& m : mixed_) {
    Eigen::Map<Eigen::VectorXd> un(u.data() + size_t(m.node * nc_), nc_);
    Eigen::VectorXd g(Eigen::Index(m.constraint_ids.size()));
    for (size_t i = 0; i < m.constraint_ids.size(); ++i) g[Eigen::Index(i)] = values_[size_t(m.constraint_ids[i])];
    Eigen::VectorXd free_part = m.basis * (m.basis.transpose() * un);
    un = free_part + m.pinv * g;
  }
}

void DofMap::add_free(std::span<double> u, std::span<const double> s, double alpha) const {
  for (int d = 0; d < n_dofs(); ++d) {
    int f = free_of_dof_[size_t(d)];
    if (f >= 0) u[size_t(d)] += alpha * s[size_t(f)];
  }
  for (const MixedNode& m : mixed_)
    for (size_t j = 0; j < m.free_ids.size(); ++j)
      for (int c = 0; c < nc_; ++c)
        u[size_t(m.node * nc_ + c)] += alpha * m.basis(c, Eigen::Index(j)) * s[size_t(m.free_ids[j])];
}

void DofMap::restrict(std::span<const double> r, std::span<double> r_free) const {
  std::fill(r_free.begin(), r_free.end(), 0.0);
  for (int d = 0; d < n_dofs(); ++d) {
    int f = free_of_dof_[size_t(d)];
    if (f >= 0) r_free[size_t(f)] += r[size_t(d)];
  }
  for (const MixedNode& m : mixed_)
    for (size_t j = 0; j < m.free_ids.size(); ++j) {
      double v = 0;
      for (int c = 0; c < nc_; ++c) v += m.basis(c, Eigen::Index(j)) * r[size_t(m.node * nc_ + c)];
      r_free[size_t(m.free_ids[j])] = v;
    }
}

}  // namespace asperity
