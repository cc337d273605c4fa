#pragma once
// User expressions such as "0.1*sin(pi*x)*y^2" or "t < 1 ? t : 1": parsed once into a tree and
// evaluated for double or for Jet<N> (which yields exact first and second derivatives).
// Grammar (C-like precedence): ternary ?:, || &&, comparisons, + -, * /, unary -, ^ (right assoc),
// calls f(a, ...), numbers, names. Names are free variables (given at parse time, values given at
// evaluation) or constants (folded at parse time). Functions: sin cos tan asin acos atan atan2
// sinh cosh tanh exp log sqrt abs pow min max
// floor ceil; constants pi and e are always known.
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "fem/errors.hpp"

namespace asperity {

// A parse error; `column` is 1-based within the expression text.
class ExpressionError : public UserError {
 public:
  ExpressionError(const std::string& what, int column) : UserError(what), column_(column) {}
  int column() const { return column_; }

 private:
  int column_;
};

class Expression {
 public:
  Expression() = default;  // the constant 0
  static Expression constant(double value);
  static Expression parse(const std::string& text, const std::vector<std::string>& variables,
                          const std::map<std::string, double>& constants = {});

  // `vars` holds the free variables in the order given to parse().
  template <class T>
  T evaluate(std::span<const T> vars) const;
  double operator()(std::span<const double> vars) const { return evaluate<double>(vars); }
  double operator()(std::initializer_list<double> vars) const {
    return evaluate<double>(std::span<const double>(vars.begin(), vars.size()));
  }

  bool is_constant() const;  // no free variable appears
  bool depends_on(int variable) const;
  const std::string& text() const { return text_; }

  struct Node;

 private:
  std::shared_ptr<const std::vector<Node>> nodes_;  // root is the last node
  std::string text_ = "0";
};

}  // namespace asperity
