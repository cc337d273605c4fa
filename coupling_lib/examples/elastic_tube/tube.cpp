#include "coupling_lib/examples/elastic_tube/tube.hpp"

#include <Eigen/SparseLU>
#include <stdexcept>
#include <vector>

namespace asperity::coupling::tube {

Eigen::VectorXd tube_law(const TubeParameters& p, const Eigen::VectorXd& pressure) {
  const double c2 = p.c2();
  Eigen::VectorXd A(pressure.size());
  for (Eigen::Index i = 0; i < pressure.size(); ++i) {
    double r = (p.p0 - 2 * c2) / (pressure[i] - 2 * c2);
    A[i] = p.A0() * r * r;
  }
  return A;
}

TubeFluid::TubeFluid(TubeParameters p) : par_(p), n_(p.cells) {
  u_ = Eigen::VectorXd::Constant(n_, par_.u0);
  p_ = Eigen::VectorXd::Constant(n_, par_.p0);
  u_old_ = u_;
  p_old_ = p_;
  A_old_ = Eigen::VectorXd::Constant(n_, par_.A0());
}

void TubeFluid::restore(const State& s) {
  u_old_ = u_ = s.u;
  p_old_ = p_ = s.p;
  A_old_ = s.A;
  p_out_old_ = p_out_ = s.p_out;
}

Eigen::VectorXd TubeFluid::residual(const Eigen::VectorXd& z, double t_new, double dt, const Eigen::VectorXd& A) const {
  // z = (u_0..u_{N-1}, p_0..p_{N-1})
  const int n = n_;
  const double dx = par_.length / n, rho = par_.rho, c = std::sqrt(par_.c2());
  auto u = [&](int i) { return z[i]; };
  auto p = [&](int i) { return z[n + i]; };
  // Outlet pressure from the incoming characteristic: p - rho c u stays what it was.
  const double p_out = p_out_old_ + rho * c * (u(n - 1) - u_old_[n - 1]);
  const double u_in = par_.inlet_velocity(t_new);
  // Rhie-Chow-like pressure term in the face mass flux: tau = 1 / (u0/dx + 1/dt).
  const double tau = 1.0 / (par_.u0 / dx + 1.0 / dt);
  const double alpha = par_.A0() * tau / (rho * dx);
  std::vector<double> Q(size_t(n) + 1), M(size_t(n) + 1), P(size_t(n) + 1);
  Q[0] = A[0] * u_in;
  M[0] = Q[0] * u_in;
  P[0] = p(0);
  for (int f = 1; f < n; ++f) {  // face between cells f-1 and f
    Q[size_t(f)] = 0.5 * (A[f - 1] * u(f - 1) + A[f] * u(f)) - alpha * (p(f) - p(f - 1));
    M[size_t(f)] = Q[size_t(f)] * 0.5 * (u(f - 1) + u(f));
    P[size_t(f)] = 0.5 * (p(f - 1) + p(f));
  }
  Q[size_t(n)] = A[n - 1] * u(n - 1) - alpha * 2 * (p_out - p(n - 1));
  M[size_t(n)] = Q[size_t(n)] * u(n - 1);
  P[size_t(n)] = p_out;
  Eigen::VectorXd r(2 * n);
  for (int i = 0; i < n; ++i) {
    r[n + i] = (A[i] - A_old_[i]) / dt + (Q[size_t(i) + 1] - Q[size_t(i)]) / dx;
    r[i] = (A[i] * u(i) - A_old_[i] * u_old_[i]) / dt + (M[size_t(i) + 1] - M[size_t(i)]) / dx +
           A[i] / rho * (P[size_t(i) + 1] - P[size_t(i)]) / dx;
  }
  return r;
}

int TubeFluid::solve(double t_new, double dt, const Eigen::VectorXd& area) {
  const int n = n_;
  Eigen::VectorXd z(2 * n);
  z << u_old_, p_old_;
  Eigen::VectorXd r = residual(z, t_new, dt, area);
  const double r0 = r.norm();
  Eigen::SparseMatrix<double> J(2 * n, 2 * n);
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  int it = 0;
  for (; it < 30 && r.norm() > 1e-12 * std::max(1.0, r0); ++it) {
    // Finite-difference Jacobian with column colouring: cell i's residuals depend on cells
    // i-1..i+1 only, so u (and p) columns three cells apart are perturbed together.
    entries.clear();
    for (int group = 0; group < 6; ++group) {
      const int var = group / 3, offset = group % 3;
      Eigen::VectorXd zp = z;
      for (int c = offset; c < n; c += 3) zp[var * n + c] += 1e-7 * std::max(1.0, std::abs(z[var * n + c]));
      const Eigen::VectorXd rp = residual(zp, t_new, dt, area);
      for (int c = offset; c < n; c += 3) {
        const double h = zp[var * n + c] - z[var * n + c];
        for (int i = std::max(0, c - 1); i <= std::min(n - 1, c + 1); ++i) {
          entries.emplace_back(i, var * n + c, (rp[i] - r[i]) / h);
          entries.emplace_back(n + i, var * n + c, (rp[n + i] - r[n + i]) / h);
        }
      }
    }
    J.setFromTriplets(entries.begin(), entries.end());
    if (it == 0) lu.analyzePattern(J);
    lu.factorize(J);
    z -= lu.solve(r);
    r = residual(z, t_new, dt, area);
    if (!r.allFinite()) throw std::runtime_error("tube fluid: Newton produced NaN");
  }
  u_ = z.head(n);
  p_ = z.tail(n);
  const double c = std::sqrt(par_.c2());
  p_out_ = p_out_old_ + par_.rho * c * (u_[n - 1] - u_old_[n - 1]);
  A_new_ = area;
  return it;
}

void TubeFluid::accept() {
  u_old_ = u_;
  p_old_ = p_;
  A_old_ = A_new_;
  p_out_old_ = p_out_;
}

}  // namespace asperity::coupling::tube
