#pragma once
// A stationary manufactured solution (d, v, p) of the poro layer: its exact values and the volume
// sources that make it solve the strong equations (v_s = 0, no rates):
//   mixture   -Div(F S) - J phi (grad p + sigma v) = f_d     (per reference volume)
//   fluid      grad p + sigma v = f_v,  sigma = mu phi k^-1  (per current volume)
//   mass       div(phi v) = f_p                              (per current volume)
// Derivatives of the expressions come exactly from Jet<2>; Div(F S) from Dual<2> over the
// same templated material law the element uses.
#include <Eigen/Dense>

#include "poro_solver/kernels.hpp"
#include "poro_solver/poro_field.hpp"

namespace asperity::poro {

struct ManufacturedPoint {
  Eigen::Vector2d d, v, grad_p;
  Eigen::Matrix2d grad_d;  // (i, J) = d d_i / d X_J
  double p = 0;
};

ManufacturedPoint manufactured_point(const Manufactured& m, const Eigen::Vector2d& X);
kernels::PointSources manufactured_sources(const PoroMaterial& mat, const Manufactured& m, const Eigen::Vector2d& X);

}  // namespace asperity::poro
