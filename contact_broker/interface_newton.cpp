#include "contact_broker/interface_newton.hpp"

#include <Eigen/Sparse>

#include "fem/errors.hpp"

namespace asperity::contact {

namespace {

using Sparse = Eigen::SparseMatrix<double>;
using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Forces of unit multipliers: slave node j gets -D_j n_j, master node k gets M_jk n_j.
Sparse force_map(const MortarCoupling& mc, int nodes, bool slave) {
  std::vector<Eigen::Triplet<double>> t;
  for (size_t j = 0; j < mc.D.size(); ++j)
    for (int i = 0; i < 2; ++i) {
      if (slave) t.emplace_back(int(2 * j) + i, int(j), -mc.D[j] * mc.normal[j][i]);
      else
        for (const auto& [k, m] : mc.M[j]) t.emplace_back(2 * k + i, int(j), m * mc.normal[j][i]);
    }
  Sparse B(2 * nodes, int(mc.D.size()));
  B.setFromTriplets(t.begin(), t.end());
  return B;
}

// The weighted gaps' derivative by one surface's nodal positions (slave: -Dt, master: +Mt).
Sparse gap_map(const MortarCoupling& mc, int nodes, bool slave) {
  std::vector<Eigen::Triplet<double>> t;
  for (size_t j = 0; j < mc.D.size(); ++j)
    for (const auto& [k, v] : slave ? mc.Dt[j] : mc.Mt[j])
      for (int i = 0; i < 2; ++i) t.emplace_back(int(j), 2 * k + i, (slave ? -v : v) * mc.normal[j][i]);
  Sparse G(int(mc.D.size()), 2 * nodes);
  G.setFromTriplets(t.begin(), t.end());
  return G;
}

int surface_nodes(const std::vector<double>& C, const std::vector<double>& f, const char* what) {
  const size_t n = f.size();
  if (n % 2 || C.size() != n * n)
    throw SolverError(std::string("interface Newton: the ") + what + " compliance has " + std::to_string(C.size()) +
                      " values for " + std::to_string(n / 2) + " nodes (expected " + std::to_string(n * n) + ")");
  return int(n / 2);
}

}  // namespace

CondensedContact condense(const MortarCoupling& mc, const std::vector<double>& Cs, const std::vector<double>& Cm,
                          const std::vector<double>& fs_used, const std::vector<double>& fm_used) {
  const int ns = surface_nodes(Cs, fs_used, "slave"), nm = surface_nodes(Cm, fm_used, "master");
  const Eigen::Map<const RowMajor> C_s(Cs.data(), 2 * ns, 2 * ns), C_m(Cm.data(), 2 * nm, 2 * nm);
  const Sparse Gs = gap_map(mc, ns, true), Gm = gap_map(mc, nm, false);
  // G C: the gaps' answer to nodal forces on each body (dense, slave nodes x forces).
  const Eigen::MatrixXd GCs = Gs * C_s, GCm = Gm * C_m;
  CondensedContact out;
  out.A = GCs * force_map(mc, ns, true) + GCm * force_map(mc, nm, false);
  out.g0 = Eigen::Map<const Eigen::VectorXd>(mc.gap.data(), Eigen::Index(mc.gap.size())) -
           GCs * Eigen::Map<const Eigen::VectorXd>(fs_used.data(), 2 * ns) -
           GCm * Eigen::Map<const Eigen::VectorXd>(fm_used.data(), 2 * nm);
  return out;
}

ActiveSetSolve solve_condensed(const CondensedContact& model, const MortarCoupling& mc, double c_n,
                               const std::vector<double>& f_n, std::vector<double>& lambda, std::vector<char>& active) {
  const int n = int(lambda.size());
  active.resize(size_t(n), 0);
  const std::vector<char> given = active;
  Eigen::VectorXd l = Eigen::Map<const Eigen::VectorXd>(lambda.data(), n);
  ActiveSetSolve rep;
  std::vector<char> set(size_t(n), 0);
  // A semismooth Newton on a piecewise-linear problem: each set is solved exactly, and a set that
  // reproduces itself is the solution. Cycling is possible for a non-M-matrix A; the cap keeps
  // the last iterate (the coupling iterates on).
  for (rep.iterations = 1; rep.iterations <= 50; ++rep.iterations) {
    const Eigen::VectorXd g = model.g0 + model.A * l;
    for (int j = 0; j < n; ++j) set[size_t(j)] = mc.projected[size_t(j)] && l[j] - f_n[size_t(j)] - c_n * g[j] > 0;
    if (rep.iterations > 1 && set == active) {
      rep.settled = true;
      break;
    }
    active = set;
    std::vector<int> in, out;
    for (int j = 0; j < n; ++j) (set[size_t(j)] ? in : out).push_back(j);
    for (int j : out) l[j] = f_n[size_t(j)];
    if (in.empty()) continue;
    Eigen::MatrixXd AAA(in.size(), in.size());
    Eigen::VectorXd rhs(in.size());
    for (size_t a = 0; a < in.size(); ++a) {
      rhs[Eigen::Index(a)] = -model.g0[in[a]];
      for (int j : out) rhs[Eigen::Index(a)] -= model.A(in[a], j) * l[j];
      for (size_t b = 0; b < in.size(); ++b) AAA(Eigen::Index(a), Eigen::Index(b)) = model.A(in[a], in[b]);
    }
    const Eigen::VectorXd la = AAA.partialPivLu().solve(rhs);
    for (size_t a = 0; a < in.size(); ++a) l[in[a]] = la[Eigen::Index(a)];
  }
  for (int j = 0; j < n; ++j) {
    lambda[size_t(j)] = l[j];
    rep.changes += active[size_t(j)] != given[size_t(j)];
  }
  return rep;
}

}  // namespace asperity::contact
