#pragma once
// The 1D elastic tube (Degroote, Bruggeman, Haelterman & Vierendeels 2008/2009; the preCICE
// tutorial "elastic-tube-1d"): unsteady incompressible flow through a tube whose cross-section
// A follows the local pressure. Our own discretisation, documented in docs/coupling.md:
//
//   fluid:  dA/dt + d(A u)/dx = 0,  d(A u)/dt + d(A u u)/dx + (A / rho) dp/dx = 0
//           finite volumes on N cells, implicit Euler, central fluxes with a Rhie-Chow-like
//           pressure term in the mass flux, inlet velocity u_in(t) at the new time level,
//           outlet: non-reflecting, p - rho c u constant along the incoming characteristic;
//           Newton with a finite-difference Jacobian (2N unknowns).
//   solid:  A = A0 (p0 - 2 c^2)^2 / (p - 2 c^2)^2 with c^2 = E / (2 r0)  (tube law, pointwise)
#include <Eigen/Dense>

namespace asperity::coupling::tube {

struct TubeParameters {
  int cells = 100;
  double length = 10, E = 10000, rho = 1, p0 = 0;
  double r0 = 1 / std::sqrt(M_PI);
  double u0 = 10, amplitude = 3, frequency = 5;  // u_in = u0 + amplitude sin(2 pi frequency t)
  double A0() const { return M_PI * r0 * r0; }
  double c2() const { return E / (2 * r0); }
  double inlet_velocity(double t) const { return u0 + amplitude * std::sin(2 * M_PI * frequency * t); }
};

// A of the tube law at each pressure.
Eigen::VectorXd tube_law(const TubeParameters& p, const Eigen::VectorXd& pressure);

class TubeFluid {
 public:
  explicit TubeFluid(TubeParameters p);
  // One implicit Euler step to t_new with the cross-sections A at t_new; returns Newton
  // iterations. Leaves the new state as trial (accept() makes it the old one).
  int solve(double t_new, double dt, const Eigen::VectorXd& area);
  void accept();
  const Eigen::VectorXd& pressure() const { return p_; }
  const Eigen::VectorXd& velocity() const { return u_; }

  struct State {
    Eigen::VectorXd u, p, A;
    double p_out;
  };
  State checkpoint() const { return {u_old_, p_old_, A_old_, p_out_old_}; }
  void restore(const State& s);

 private:
  Eigen::VectorXd residual(const Eigen::VectorXd& z, double t_new, double dt, const Eigen::VectorXd& A) const;
  TubeParameters par_;
  int n_;
  Eigen::VectorXd u_, p_, u_old_, p_old_, A_old_;
  double p_out_old_ = 0, p_out_ = 0;
  Eigen::VectorXd A_new_;
};

}  // namespace asperity::coupling::tube
