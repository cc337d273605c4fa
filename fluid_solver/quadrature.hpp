#pragma once
// Gauss-Legendre points on [-1, 1] used by the fluid field's face, boundary and error integrals.
namespace asperity::fluid {
constexpr double kGauss2[2] = {-0.57735026918962576, 0.57735026918962576};
constexpr double kGauss3[3] = {-0.77459666924148338, 0.0, 0.77459666924148338};
constexpr double kGauss3w[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
}  // namespace asperity::fluid
