#include "fem/expression.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>

#include "base/text.hpp"
#include "fem/jet.hpp"

namespace asperity {

// clang-format off
enum class Op {
  number, variable, neg, add, sub, mul, div, pow, lt, le, gt, ge, eq, ne, land, lor, select,
  sin, cos, tan, asin, acos, atan, atan2, sinh, cosh, tanh, exp, log, sqrt, abs, min, max,
  floor, ceil
};
// clang-format on

struct Expression::Node {
  Op op = Op::number;
  double value = 0;  // number
  int slot = -1;     // variable
  int a = -1, b = -1, c = -1;
};

namespace {

struct FunctionInfo {
  const char* name;
  Op op;
  int arity;
};
constexpr FunctionInfo kFunctions[] = {
    {"sin", Op::sin, 1},   {"cos", Op::cos, 1},     {"tan", Op::tan, 1},     {"asin", Op::asin, 1},
    {"acos", Op::acos, 1}, {"atan", Op::atan, 1},   {"atan2", Op::atan2, 2}, {"sinh", Op::sinh, 1},
    {"cosh", Op::cosh, 1}, {"tanh", Op::tanh, 1},   {"exp", Op::exp, 1},     {"log", Op::log, 1},
    {"sqrt", Op::sqrt, 1}, {"abs", Op::abs, 1},     {"pow", Op::pow, 2},     {"min", Op::min, 2},
    {"max", Op::max, 2},   {"floor", Op::floor, 1}, {"ceil", Op::ceil, 1}};

class Parser {
 public:
  Parser(const std::string& text, const std::vector<std::string>& variables,
         const std::map<std::string, double>& constants, std::vector<Expression::Node>& out)
      : s_(text), vars_(variables), consts_(constants), nodes_(out) {}

  void parse() {
    ternary();
    skip();
    if (pos_ < s_.size()) fail("unexpected '" + std::string(1, s_[pos_]) + "'");
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw ExpressionError("in expression \"" + s_ + "\" at column " + std::to_string(pos_ + 1) + ": " + what,
                          int(pos_ + 1));
  }
  void skip() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool accept(const char* tok) {
    skip();
    size_t n = std::char_traits<char>::length(tok);
    if (s_.compare(pos_, n, tok) == 0) {
      pos_ += n;
      return true;
    }
    return false;
  }
  void expect(const char* tok) {
    if (!accept(tok)) fail(std::string("expected '") + tok + "'");
  }
  int push(Expression::Node n) {
    nodes_.push_back(n);
    return int(nodes_.size()) - 1;
  }
  int binary(Op op, int a, int b) { return push({op, 0, -1, a, b, -1}); }

  int ternary() {
    int c = logical_or();
    if (accept("?")) {
      int a = ternary();
      expect(":");
      int b = ternary();
      return push({Op::select, 0, -1, c, a, b});
    }
    return c;
  }
  int logical_or() {
    int a = logical_and();
    while (accept("||")) a = binary(Op::lor, a, logical_and());
    return a;
  }
  int logical_and() {
    int a = comparison();
    while (accept("&&")) a = binary(Op::land, a, comparison());
    return a;
  }
  int comparison() {
    int a = additive();
    for (;;) {
      if (accept("<=")) a = binary(Op::le, a, additive());
      else if (accept(">=")) a = binary(Op::ge, a, additive());
      else if (accept("==")) a = binary(Op::eq, a, additive());
      else if (accept("!=")) a = binary(Op::ne, a, additive());
      else if (accept("<")) a = binary(Op::lt, a, additive());
      else if (accept(">")) a = binary(Op::gt, a, additive());
      else return a;
    }
  }
  int additive() {
    int a = multiplicative();
    for (;;) {
      if (accept("+")) a = binary(Op::add, a, multiplicative());
      else if (accept("-")) a = binary(Op::sub, a, multiplicative());
      else return a;
    }
  }
  int multiplicative() {
    int a = unary();
    for (;;) {
      if (accept("*")) a = binary(Op::mul, a, unary());
      else if (accept("/")) a = binary(Op::div, a, unary());
      else return a;
    }
  }
  int unary() {
    if (accept("-")) return push({Op::neg, 0, -1, unary(), -1, -1});
    if (accept("+")) return unary();
    return power();
  }
  int power() {
    int a = primary();
    if (accept("^")) return binary(Op::pow, a, unary());  // right associative, binds -x^2 as -(x^2)
    return a;
  }
  int primary() {
    skip();
    if (pos_ >= s_.size()) fail("unexpected end of expression");
    char ch = s_[pos_];
    if (ch == '(') {
      ++pos_;
      int a = ternary();
      expect(")");
      return a;
    }
    if (std::isdigit(static_cast<unsigned char>(ch)) || ch == '.') {
      const char* begin = s_.c_str() + pos_;
      char* end = nullptr;
      double v = std::strtod(begin, &end);
      if (end == begin) fail("bad number");
      pos_ += size_t(end - begin);
      return push({Op::number, v});
    }
    if (std::isalpha(static_cast<unsigned char>(ch)) || ch == '_') {
      size_t start = pos_;
      while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_')) ++pos_;
      std::string name = s_.substr(start, pos_ - start);
      skip();
      if (pos_ < s_.size() && s_[pos_] == '(') return call(name, start);
      return name_ref(name, start);
    }
    fail("unexpected '" + std::string(1, ch) + "'");
  }
  int call(const std::string& name, size_t start) {
    for (const auto& f : kFunctions) {
      if (name != f.name) continue;
      expect("(");
      int args[2] = {-1, -1};
      for (int i = 0; i < f.arity; ++i) {
        if (i > 0) expect(",");
        args[i] = ternary();
      }
      expect(")");
      return push({f.op, 0, -1, args[0], args[1], -1});
    }
    pos_ = start;
    fail("unknown function '" + name + "'" + suggestion(name));
  }
  int name_ref(const std::string& name, size_t start) {
    for (size_t i = 0; i < vars_.size(); ++i)
      if (vars_[i] == name) return push({Op::variable, 0, int(i)});
    if (auto it = consts_.find(name); it != consts_.end()) return push({Op::number, it->second});
    if (name == "pi") return push({Op::number, M_PI});
    if (name == "e") return push({Op::number, M_E});
    pos_ = start;
    std::string known;
    for (const auto& v : vars_) known += (known.empty() ? "" : ", ") + v;
    fail("unknown name '" + name + "'" + suggestion(name) + (known.empty() ? "" : " (variables here: " + known + ")"));
  }
  std::string suggestion(const std::string& name) const {
    std::vector<std::string> candidates(vars_.begin(), vars_.end());
    for (const auto& [k, v] : consts_) candidates.push_back(k);
    for (const auto& f : kFunctions) candidates.push_back(f.name);
    return did_you_mean(name, candidates);
  }

  const std::string& s_;
  const std::vector<std::string>& vars_;
  const std::map<std::string, double>& consts_;
  std::vector<Expression::Node>& nodes_;
  size_t pos_ = 0;
};

template <class T>
T eval(const std::vector<Expression::Node>& n, int i, std::span<const T> vars) {
  using std::abs, std::acos, std::asin, std::atan, std::atan2, std::cos, std::cosh, std::exp, std::log, std::pow,
      std::sin, std::sinh, std::sqrt, std::tan, std::tanh;
  const Expression::Node& e = n[size_t(i)];
  auto A = [&] { return eval<T>(n, e.a, vars); };
  auto B = [&] { return eval<T>(n, e.b, vars); };
  auto truth = [](bool b) { return T(b ? 1.0 : 0.0); };
  switch (e.op) {
    case Op::number:
      return T(e.value);
    case Op::variable:
      return vars[size_t(e.slot)];
    case Op::neg:
      return -A();
    case Op::add:
      return A() + B();
    case Op::sub:
      return A() - B();
    case Op::mul:
      return A() * B();
    case Op::div:
      return A() / B();
    case Op::pow:
      return pow(A(), B());
    case Op::lt:
      return truth(value_of(A()) < value_of(B()));
    case Op::le:
      return truth(value_of(A()) <= value_of(B()));
    case Op::gt:
      return truth(value_of(A()) > value_of(B()));
    case Op::ge:
      return truth(value_of(A()) >= value_of(B()));
    case Op::eq:
      return truth(value_of(A()) == value_of(B()));
    case Op::ne:
      return truth(value_of(A()) != value_of(B()));
    case Op::land:
      return truth(value_of(A()) != 0 && value_of(B()) != 0);
    case Op::lor:
      return truth(value_of(A()) != 0 || value_of(B()) != 0);
    case Op::select:
      return value_of(A()) != 0 ? B() : eval<T>(n, e.c, vars);
    case Op::sin:
      return sin(A());
    case Op::cos:
      return cos(A());
    case Op::tan:
      return tan(A());
    case Op::asin:
      return asin(A());
    case Op::acos:
      return acos(A());
    case Op::atan:
      return atan(A());
    case Op::atan2:
      return atan2(A(), B());
    case Op::sinh:
      return sinh(A());
    case Op::cosh:
      return cosh(A());
    case Op::tanh:
      return tanh(A());
    case Op::exp:
      return exp(A());
    case Op::log:
      return log(A());
    case Op::sqrt:
      return sqrt(A());
    case Op::abs:
      return abs(A());
    case Op::min: {
      T a = A(), b = B();
      return value_of(a) <= value_of(b) ? a : b;
    }
    case Op::max: {
      T a = A(), b = B();
      return value_of(a) >= value_of(b) ? a : b;
    }
    case Op::floor:
      return T(std::floor(value_of(A())));  // piecewise constant: no derivative
    case Op::ceil:
      return T(std::ceil(value_of(A())));
  }
  return T(0.0);
}

}  // namespace

Expression Expression::constant(double value) {
  Expression e;
  e.nodes_ = std::make_shared<std::vector<Node>>(std::vector<Node>{{Op::number, value}});
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", value);
  e.text_ = buf;
  return e;
}

Expression Expression::parse(const std::string& text, const std::vector<std::string>& variables,
                             const std::map<std::string, double>& constants) {
  auto nodes = std::make_shared<std::vector<Node>>();
  Parser(text, variables, constants, *nodes).parse();
  Expression e;
  e.nodes_ = std::move(nodes);
  e.text_ = text;
  return e;
}

template <class T>
T Expression::evaluate(std::span<const T> vars) const {
  if (!nodes_) return T(0.0);
  return eval<T>(*nodes_, int(nodes_->size()) - 1, vars);
}

bool Expression::depends_on(int variable) const {
  if (!nodes_) return false;
  for (const Node& n : *nodes_)
    if (n.op == Op::variable && n.slot == variable) return true;
  return false;
}

bool Expression::is_constant() const {
  if (!nodes_) return true;
  for (const Node& n : *nodes_)
    if (n.op == Op::variable) return false;
  return true;
}

template double Expression::evaluate<double>(std::span<const double>) const;
template Jet<2> Expression::evaluate<Jet<2>>(std::span<const Jet<2>>) const;
template Jet<3> Expression::evaluate<Jet<3>>(std::span<const Jet<3>>) const;

}  // namespace asperity
