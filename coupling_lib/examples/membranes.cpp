#include "coupling_lib/examples/membranes.hpp"

#include <Eigen/SparseCholesky>

namespace asperity::coupling::toy {

double load(const PatchSpec& s, int j, double t) {
  // Varies along the interface so that every interface mode takes part.
  return s.f0 * (1 + t) * (1 + 0.4 * j - 0.07 * j * j);
}

namespace {

// Stiffness of an (nx+1) x m grid of unit springs plus springs to ground.
Eigen::SparseMatrix<double> grid_stiffness(int nx, int m, double ground) {
  std::vector<Eigen::Triplet<double>> t;
  auto id = [m](int i, int j) { return i * m + j; };
  auto spring = [&](int a, int b) {
    t.emplace_back(a, a, 1.0);
    t.emplace_back(b, b, 1.0);
    t.emplace_back(a, b, -1.0);
    t.emplace_back(b, a, -1.0);
  };
  for (int i = 0; i <= nx; ++i)
    for (int j = 0; j < m; ++j) {
      if (i < nx) spring(id(i, j), id(i + 1, j));
      if (j + 1 < m) spring(id(i, j), id(i, j + 1));
      t.emplace_back(id(i, j), id(i, j), ground);
    }
  int n = (nx + 1) * m;
  Eigen::SparseMatrix<double> K(n, n);
  K.setFromTriplets(t.begin(), t.end());
  return K;
}

// Solves K u = f with u prescribed on `fixed` dofs (values in u on entry).
void solve_constrained(const Eigen::SparseMatrix<double>& K, const Eigen::VectorXd& f, const std::vector<char>& fixed,
                       Eigen::VectorXd& u) {
  const int n = int(K.rows());
  std::vector<int> map(size_t(n), -1);
  int nf = 0;
  for (int i = 0; i < n; ++i)
    if (!fixed[size_t(i)]) map[size_t(i)] = nf++;
  std::vector<Eigen::Triplet<double>> t;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nf);
  for (int i = 0; i < n; ++i)
    if (map[size_t(i)] >= 0) rhs[map[size_t(i)]] = f[i];
  for (int k = 0; k < K.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, k); it; ++it) {
      int r = int(it.row()), c = int(it.col());
      if (map[size_t(r)] < 0) continue;
      if (map[size_t(c)] >= 0) t.emplace_back(map[size_t(r)], map[size_t(c)], it.value());
      else rhs[map[size_t(r)]] -= it.value() * u[c];
    }
  Eigen::SparseMatrix<double> Kf(nf, nf);
  Kf.setFromTriplets(t.begin(), t.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(Kf);
  Eigen::VectorXd x = ldlt.solve(rhs);
  for (int i = 0; i < n; ++i)
    if (map[size_t(i)] >= 0) u[i] = x[map[size_t(i)]];
}

}  // namespace

MembranePatch::MembranePatch(PatchSpec s) : s_(s) {
  K_ = grid_stiffness(s_.nx, s_.m, s_.ground);
  u_ = Eigen::VectorXd::Zero(K_.rows());
  f_ = Eigen::VectorXd::Zero(K_.rows());
}

void MembranePatch::solve(double t, const Eigen::VectorXd& left_d, const Eigen::VectorXd& right_lambda) {
  for (int i = 0; i <= s_.nx; ++i)
    for (int j = 0; j < s_.m; ++j) f_[node(i, j)] = load(s_, j, t);
  Eigen::VectorXd f = f_;
  std::vector<char> fixed(size_t(K_.rows()), 0);
  u_.setZero();
  for (int j = 0; j < s_.m; ++j) {
    if (s_.fixed_left) fixed[size_t(node(0, j))] = 1, u_[node(0, j)] = 0;
    if (s_.dirichlet_left) fixed[size_t(node(0, j))] = 1, u_[node(0, j)] = left_d[j];
    if (s_.neumann_right) f[node(s_.nx, j)] += right_lambda[j];
  }
  solve_constrained(K_, f, fixed, u_);
}

Eigen::VectorXd MembranePatch::right_displacement() const {
  Eigen::VectorXd d(s_.m);
  for (int j = 0; j < s_.m; ++j) d[j] = u_[node(s_.nx, j)];
  return d;
}

Eigen::VectorXd MembranePatch::left_force() const {
  // Minus this patch's internal-minus-external force at its left column.
  Eigen::VectorXd r = K_ * u_ - f_, lam(s_.m);
  for (int j = 0; j < s_.m; ++j) lam[j] = -r[node(0, j)];
  return lam;
}

Eigen::VectorXd MembranePatch::column_coords(int i) const {
  Eigen::VectorXd c(2 * s_.m);
  for (int j = 0; j < s_.m; ++j) c[2 * j] = i, c[2 * j + 1] = j;
  return c;
}

std::vector<Eigen::VectorXd> monolithic_interfaces(const std::vector<PatchSpec>& chain, double t) {
  // One grid: patches share their interface columns; shared nodes carry both patches' loads.
  const int m = chain.front().m;
  int nx = 0;
  std::vector<int> offset;
  for (const auto& p : chain) offset.push_back(nx), nx += p.nx;
  const int n = (nx + 1) * m;
  std::vector<Eigen::Triplet<double>> trip;
  Eigen::VectorXd f = Eigen::VectorXd::Zero(n);
  for (size_t k = 0; k < chain.size(); ++k) {
    Eigen::SparseMatrix<double> Kp = grid_stiffness(chain[k].nx, m, chain[k].ground);
    const int base = offset[k] * m;
    for (int c = 0; c < Kp.outerSize(); ++c)
      for (Eigen::SparseMatrix<double>::InnerIterator it(Kp, c); it; ++it)
        trip.emplace_back(base + int(it.row()), base + int(it.col()), it.value());
    for (int i = 0; i < Kp.rows(); ++i) f[base + i] += load(chain[k], i % m, t);
  }
  Eigen::SparseMatrix<double> K(n, n);
  K.setFromTriplets(trip.begin(), trip.end());
  std::vector<char> fixed(size_t(n), 0);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n);
  for (int j = 0; j < m; ++j) fixed[size_t(j)] = 1;
  solve_constrained(K, f, fixed, u);
  std::vector<Eigen::VectorXd> out;
  for (size_t k = 1; k < chain.size(); ++k) out.push_back(u.segment(offset[k] * m, m));
  return out;
}

}  // namespace asperity::coupling::toy

namespace asperity::coupling::toy {

CouplingConfig membrane_chain_config(int patches) {
  CouplingConfig c;
  for (int k = 0; k < patches; ++k) c.participants.push_back("patch" + std::to_string(k));
  for (int k = 0; k + 1 < patches; ++k) {
    std::string g = "gamma" + std::to_string(k), a = c.participants[size_t(k)], b = c.participants[size_t(k) + 1];
    c.meshes.push_back({g, a, 2});
    c.data.push_back({"d" + std::to_string(k), g, 1, a, {b}});
    c.data.push_back({"lambda" + std::to_string(k), g, 1, b, {a}});
  }
  return c;
}

std::vector<PatchSpec> default_chain(int patches, int m) {
  std::vector<PatchSpec> chain;
  for (int k = 0; k < patches; ++k) {
    PatchSpec s;
    s.m = m;
    s.nx = 3 + k;
    s.f0 = 1.0 + 0.5 * k;
    s.fixed_left = k == 0;
    s.dirichlet_left = k > 0;
    s.neumann_right = k + 1 < patches;
    chain.push_back(s);
  }
  return chain;
}

PatchResult run_membrane_participant(int k, const std::vector<PatchSpec>& chain, Participant& p,
                                     const std::function<void(const MembranePatch&, double)>& on_window) {
  const int last = int(chain.size()) - 1;
  MembranePatch patch(chain[size_t(k)]);
  const int m = chain[size_t(k)].m;
  const std::string left = "gamma" + std::to_string(k - 1), right = "gamma" + std::to_string(k);
  if (k < last) {
    Eigen::VectorXd c = patch.column_coords(chain[size_t(k)].nx);
    std::vector<std::array<int, 2>> segs;
    for (int j = 0; j + 1 < m; ++j) segs.push_back({j, j + 1});
    p.set_mesh(right, std::span<const double>(c.data(), size_t(c.size())), segs);
  }
  p.initialize();
  Eigen::VectorXd d_left = Eigen::VectorXd::Zero(m), lam_right = Eigen::VectorXd::Zero(m);
  while (p.is_coupling_ongoing()) {
    double dt = p.max_time_step_size();
    if (k > 0) p.read_data(left, "d" + std::to_string(k - 1), std::span<double>(d_left.data(), size_t(m)));
    if (k < last) p.read_data(right, "lambda" + std::to_string(k), std::span<double>(lam_right.data(), size_t(m)));
    patch.solve(p.time() + dt, d_left, lam_right);  // static: solved at the window's end time
    if (k < last) {
      Eigen::VectorXd d = patch.right_displacement();
      p.write_data(right, "d" + std::to_string(k), std::span<const double>(d.data(), size_t(m)));
    }
    if (k > 0) {
      Eigen::VectorXd l = patch.left_force();
      p.write_data(left, "lambda" + std::to_string(k - 1), std::span<const double>(l.data(), size_t(m)));
    }
    p.advance(dt);
    if (on_window && p.is_time_window_complete() && !p.requires_reading_checkpoint()) on_window(patch, p.time());
  }
  p.finalize();
  PatchResult r;
  if (k > 0) r.interfaces.emplace_back(k - 1, d_left);  // what it last received (converged input)
  if (k < last) r.interfaces.emplace_back(k, patch.right_displacement());
  return r;
}

}  // namespace asperity::coupling::toy
