#pragma once
// First-order forward-mode automatic differentiation: a value with its derivatives with respect to
// N independent variables. Element kernels written once for a scalar type T give the residual with
// T = double and residual plus exact tangent with T = Dual<N> (N = local unknowns of the cell).
#include <Eigen/Dense>
#include <cmath>

namespace asperity {
// One-line operator definitions read as a table: not reformatted.
// clang-format off

template <int N>
struct Dual {
  using Grad = Eigen::Matrix<double, N, 1>;
  double v = 0;
  Grad d = Grad::Zero();

  Dual() = default;
  Dual(double value) : v(value) {}  // NOLINT: constants convert implicitly
  Dual(double value, const Grad& grad) : v(value), d(grad) {}
  static Dual variable(double value, int i) {
    Dual r(value);
    r.d[i] = 1;
    return r;
  }
  // f(a) given f and f' at a.v.
  static Dual chain(const Dual& a, double f, double df) { return Dual(f, df * a.d); }

  Dual& operator+=(const Dual& b) { v += b.v; d += b.d; return *this; }
  Dual& operator-=(const Dual& b) { v -= b.v; d -= b.d; return *this; }
  Dual& operator*=(const Dual& b) { d = d * b.v + v * b.d; v *= b.v; return *this; }
  Dual& operator*=(double b) { v *= b; d *= b; return *this; }
};

template <int N> Dual<N> operator+(Dual<N> a, const Dual<N>& b) { return a += b; }
template <int N> Dual<N> operator-(Dual<N> a, const Dual<N>& b) { return a -= b; }
template <int N> Dual<N> operator*(Dual<N> a, const Dual<N>& b) { return a *= b; }
template <int N> Dual<N> operator+(Dual<N> a, double b) { a.v += b; return a; }
template <int N> Dual<N> operator+(double b, Dual<N> a) { a.v += b; return a; }
template <int N> Dual<N> operator-(Dual<N> a, double b) { a.v -= b; return a; }
template <int N> Dual<N> operator-(double b, const Dual<N>& a) { return Dual<N>(b - a.v, -a.d); }
template <int N> Dual<N> operator-(const Dual<N>& a) { return Dual<N>(-a.v, -a.d); }
template <int N> Dual<N> operator*(Dual<N> a, double b) { return a *= b; }
template <int N> Dual<N> operator*(double b, Dual<N> a) { return a *= b; }
template <int N> Dual<N> operator/(const Dual<N>& a, double b) { return a * (1.0 / b); }
template <int N> Dual<N> operator/(const Dual<N>& a, const Dual<N>& b) {
  const double q = a.v / b.v;
  return Dual<N>(q, (a.d - q * b.d) / b.v);
}
template <int N> Dual<N> operator/(double a, const Dual<N>& b) {
  const double q = a / b.v;
  return Dual<N>(q, (-q / b.v) * b.d);
}
template <int N> bool operator<(const Dual<N>& a, double b) { return a.v < b; }
template <int N> bool operator>(const Dual<N>& a, double b) { return a.v > b; }

template <int N> Dual<N> sqrt(const Dual<N>& a) {
  const double s = std::sqrt(a.v);
  return Dual<N>::chain(a, s, 0.5 / s);
}
template <int N> Dual<N> log(const Dual<N>& a) { return Dual<N>::chain(a, std::log(a.v), 1 / a.v); }
template <int N> Dual<N> exp(const Dual<N>& a) {
  const double e = std::exp(a.v);
  return Dual<N>::chain(a, e, e);
}
template <int N> Dual<N> sin(const Dual<N>& a) { return Dual<N>::chain(a, std::sin(a.v), std::cos(a.v)); }
template <int N> Dual<N> cos(const Dual<N>& a) { return Dual<N>::chain(a, std::cos(a.v), -std::sin(a.v)); }
// Integer powers keep negative bases valid (the (tr C - 3)^alpha term of the poro skeleton).
template <int N> Dual<N> ipow(const Dual<N>& a, int n) {
  if (n == 0) return Dual<N>(1.0);
  const double f1 = std::pow(a.v, n - 1);
  return Dual<N>::chain(a, f1 * a.v, n * f1);
}
inline double ipow(double a, int n) { return std::pow(a, n); }

// Value of a double or a Dual, for branching and error messages.
inline double val(double a) { return a; }
template <int N> double val(const Dual<N>& a) { return a.v; }

// clang-format on
}  // namespace asperity
