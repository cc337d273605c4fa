#pragma once
// Boundary conditions shared by the field solvers: prescribed vector components and tractions on
// named boundaries, as expressions of (x, y, t) times a time curve.
#include <array>
#include <string>

#include "fem/expression.hpp"
#include "fem/time_curve.hpp"

namespace asperity {

// Expressions of (x, y, t) for each component.
using VectorExpression = std::array<Expression, 2>;

struct DirichletCondition {
  std::string boundary;
  enum class Components { all, x, y, normal } components = Components::all;
  VectorExpression value;  // value[0] only for x, y, normal
  TimeCurve curve;
};

struct LoadCondition {
  std::string boundary;
  VectorExpression value;  // nominal traction per reference length
  TimeCurve curve;
  bool total_force = false;  // value is a total force spread over the reference length
};

}  // namespace asperity
