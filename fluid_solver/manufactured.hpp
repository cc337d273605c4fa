#pragma once
// Manufactured Navier-Stokes solutions (exact, divergence-free velocity; forcing computed by hand).
#include <memory>

#include "fluid_solver/fluid_field.hpp"

namespace asperity::fluid {

// u = U (sin(k x) cos(k y), -cos(k x) sin(k y)),  p = P cos(k x) cos(k y),  k = pi / L.
// Its forcing: rho (u.grad u) - mu lap u + grad p with u.grad u = U^2 k/2 (sin 2kx, sin 2ky) and
// lap u = -2 k^2 u.
std::shared_ptr<const ExactFlow> vortex_flow(double U, double P, double L, const kernels::Flow& flow);

}  // namespace asperity::fluid
