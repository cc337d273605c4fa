#pragma once
// Load and boundary-value time curves: an expression of t, or a table interpolated linearly and
// held constant outside its range.
#include <string>
#include <utility>
#include <vector>

#include "fem/expression.hpp"

namespace asperity {

class TimeCurve {
 public:
  TimeCurve() : TimeCurve(Expression::constant(1.0)) {}
  explicit TimeCurve(Expression of_t) : expr_(std::move(of_t)) {}
  // `table` holds (t, value) pairs with strictly increasing t.
  explicit TimeCurve(std::vector<std::pair<double, double>> table);
  double operator()(double t) const;

 private:
  Expression expr_;
  std::vector<std::pair<double, double>> table_;
};

}  // namespace asperity
