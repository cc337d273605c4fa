#pragma once
// Second-order forward-mode automatic differentiation: a value with its gradient and Hessian with
// respect to N independent variables. Used to evaluate user expressions (manufactured solutions)
// together with their exact first and second derivatives.
#include <Eigen/Dense>
#include <cmath>

namespace asperity {
// One-line operator definitions read as a table: not reformatted.
// clang-format off

template <int N>
struct Jet {
  using Vec = Eigen::Matrix<double, N, 1>;
  using Mat = Eigen::Matrix<double, N, N>;
  double v = 0;
  Vec g = Vec::Zero();
  Mat h = Mat::Zero();

  Jet() = default;
  Jet(double value) : v(value) {}  // NOLINT: constants convert implicitly
  static Jet variable(double value, int i) {
    Jet j(value);
    j.g[i] = 1;
    return j;
  }
  // f(a) given f, f', f'' at a.v (chain rule to second order).
  static Jet chain(const Jet& a, double f, double df, double d2f) {
    Jet r(f);
    r.g = df * a.g;
    r.h = df * a.h + d2f * a.g * a.g.transpose();
    return r;
  }
};

template <int N> Jet<N> operator+(const Jet<N>& a, const Jet<N>& b) {
  Jet<N> r(a.v + b.v); r.g = a.g + b.g; r.h = a.h + b.h; return r;
}
template <int N> Jet<N> operator-(const Jet<N>& a, const Jet<N>& b) {
  Jet<N> r(a.v - b.v); r.g = a.g - b.g; r.h = a.h - b.h; return r;
}
template <int N> Jet<N> operator-(const Jet<N>& a) {
  Jet<N> r(-a.v); r.g = -a.g; r.h = -a.h; return r;
}
template <int N> Jet<N> operator*(const Jet<N>& a, const Jet<N>& b) {
  Jet<N> r(a.v * b.v);
  r.g = a.g * b.v + a.v * b.g;
  r.h = a.h * b.v + a.v * b.h + a.g * b.g.transpose() + b.g * a.g.transpose();
  return r;
}
template <int N> Jet<N> reciprocal(const Jet<N>& a) {
  double i = 1.0 / a.v;
  return Jet<N>::chain(a, i, -i * i, 2 * i * i * i);
}
template <int N> Jet<N> operator/(const Jet<N>& a, const Jet<N>& b) { return a * reciprocal(b); }

// Scalar functions on double and Jet share one spelling so expression code is written once.
inline double value_of(double a) { return a; }
template <int N> double value_of(const Jet<N>& a) { return a.v; }

template <int N> Jet<N> sin(const Jet<N>& a) {
  return Jet<N>::chain(a, std::sin(a.v), std::cos(a.v), -std::sin(a.v));
}
template <int N> Jet<N> cos(const Jet<N>& a) {
  return Jet<N>::chain(a, std::cos(a.v), -std::sin(a.v), -std::cos(a.v));
}
template <int N> Jet<N> tan(const Jet<N>& a) {
  double t = std::tan(a.v), s = 1 + t * t;
  return Jet<N>::chain(a, t, s, 2 * t * s);
}
template <int N> Jet<N> exp(const Jet<N>& a) {
  double e = std::exp(a.v);
  return Jet<N>::chain(a, e, e, e);
}
template <int N> Jet<N> log(const Jet<N>& a) {
  return Jet<N>::chain(a, std::log(a.v), 1 / a.v, -1 / (a.v * a.v));
}
template <int N> Jet<N> sqrt(const Jet<N>& a) {
  double s = std::sqrt(a.v);
  return Jet<N>::chain(a, s, 0.5 / s, -0.25 / (s * a.v));
}
template <int N> Jet<N> sinh(const Jet<N>& a) {
  return Jet<N>::chain(a, std::sinh(a.v), std::cosh(a.v), std::sinh(a.v));
}
template <int N> Jet<N> cosh(const Jet<N>& a) {
  return Jet<N>::chain(a, std::cosh(a.v), std::sinh(a.v), std::cosh(a.v));
}
template <int N> Jet<N> tanh(const Jet<N>& a) {
  double t = std::tanh(a.v), s = 1 - t * t;
  return Jet<N>::chain(a, t, s, -2 * t * s);
}
template <int N> Jet<N> asin(const Jet<N>& a) {
  double q = 1 - a.v * a.v;
  return Jet<N>::chain(a, std::asin(a.v), 1 / std::sqrt(q), a.v / (q * std::sqrt(q)));
}
template <int N> Jet<N> acos(const Jet<N>& a) {
  double q = 1 - a.v * a.v;
  return Jet<N>::chain(a, std::acos(a.v), -1 / std::sqrt(q), -a.v / (q * std::sqrt(q)));
}
template <int N> Jet<N> atan(const Jet<N>& a) {
  double q = 1 + a.v * a.v;
  return Jet<N>::chain(a, std::atan(a.v), 1 / q, -2 * a.v / (q * q));
}
template <int N> Jet<N> abs(const Jet<N>& a) { return a.v < 0 ? -a : a; }
// Power with a constant exponent keeps negative bases with integer exponents valid.
template <int N> Jet<N> pow_const(const Jet<N>& a, double b) {
  double f = std::pow(a.v, b);
  double df = b * std::pow(a.v, b - 1);
  double d2f = b * (b - 1) * std::pow(a.v, b - 2);
  return Jet<N>::chain(a, f, df, d2f);
}
template <int N> Jet<N> pow(const Jet<N>& a, const Jet<N>& b) {
  if (b.g.isZero() && b.h.isZero()) return pow_const(a, b.v);
  return exp(b * log(a));
}
template <int N> Jet<N> atan2(const Jet<N>& y, const Jet<N>& x) {
  // atan2 = atan(y/x) up to a constant branch offset, which has no derivatives.
  Jet<N> r = atan(y / x);
  r.v = std::atan2(y.v, x.v);
  return r;
}
inline double pow_const(double a, double b) { return std::pow(a, b); }

// clang-format on
}  // namespace asperity
