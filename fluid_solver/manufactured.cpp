#include "fluid_solver/manufactured.hpp"

#include <cmath>

namespace asperity::fluid {

std::shared_ptr<const ExactFlow> vortex_flow(double U, double P, double L, const kernels::Flow& flow) {
  auto e = std::make_shared<ExactFlow>();
  const double k = M_PI / L, rho = flow.rho, mu = flow.mu;
  e->u = [=](const Vec2& x) {
    return Vec2(U * std::sin(k * x.x()) * std::cos(k * x.y()), -U * std::cos(k * x.x()) * std::sin(k * x.y()));
  };
  e->grad_u = [=](const Vec2& x) {
    const double sx = std::sin(k * x.x()), cx = std::cos(k * x.x()), sy = std::sin(k * x.y()), cy = std::cos(k * x.y());
    Eigen::Matrix2d G;
    G << U * k * cx * cy, -U * k * sx * sy, U * k * sx * sy, -U * k * cx * cy;
    return G;
  };
  e->p = [=](const Vec2& x) { return P * std::cos(k * x.x()) * std::cos(k * x.y()); };
  e->force = [=](const Vec2& x) {
    const double sx = std::sin(k * x.x()), cx = std::cos(k * x.x()), sy = std::sin(k * x.y()), cy = std::cos(k * x.y());
    const Vec2 u(U * sx * cy, -U * cx * sy);
    const Vec2 conv = 0.5 * U * U * k * Vec2(std::sin(2 * k * x.x()), std::sin(2 * k * x.y()));
    const Vec2 gp = -P * k * Vec2(sx * cy, cx * sy);
    return Vec2(rho * conv + 2 * mu * k * k * u + gp);
  };
  return e;
}

}  // namespace asperity::fluid
