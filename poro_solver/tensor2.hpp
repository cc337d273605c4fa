#pragma once
// Tiny 2-vectors and 2x2 matrices over a scalar type T (double or Dual<N>), for kernels written
// once and differentiated automatically. Eigen is kept for the double-only code.
#include <type_traits>

namespace asperity::poro {
// One-line operator definitions read as a table: not reformatted.
// clang-format off

template <class T>
struct V2 {
  T x{}, y{};
  T operator[](int i) const { return i == 0 ? x : y; }
};

template <class T>
struct M2 {
  T a{}, b{}, c{}, d{};  // [[a, b], [c, d]]
  T operator()(int i, int j) const { return i == 0 ? (j == 0 ? a : b) : (j == 0 ? c : d); }
  static M2 identity() { return {T(1.0), T(0.0), T(0.0), T(1.0)}; }
};

template <class T> V2<T> operator+(const V2<T>& u, const V2<T>& v) { return {u.x + v.x, u.y + v.y}; }
template <class T> V2<T> operator-(const V2<T>& u, const V2<T>& v) { return {u.x - v.x, u.y - v.y}; }
template <class T> V2<T> operator*(const T& s, const V2<T>& u) { return {s * u.x, s * u.y}; }
template <class T> requires(!std::is_same_v<T, double>)
V2<T> operator*(double s, const V2<T>& u) { return {s * u.x, s * u.y}; }
template <class T> T dot(const V2<T>& u, const V2<T>& v) { return u.x * v.x + u.y * v.y; }
template <class T> requires(!std::is_same_v<T, double>)
T dot(const V2<T>& u, const V2<double>& v) { return u.x * v.x + u.y * v.y; }

template <class T> M2<T> operator+(const M2<T>& A, const M2<T>& B) {
  return {A.a + B.a, A.b + B.b, A.c + B.c, A.d + B.d};
}
template <class T> M2<T> operator*(const T& s, const M2<T>& A) {
  return {s * A.a, s * A.b, s * A.c, s * A.d};
}
template <class T> requires(!std::is_same_v<T, double>)
M2<T> operator*(double s, const M2<T>& A) { return {s * A.a, s * A.b, s * A.c, s * A.d}; }
template <class T> M2<T> operator*(const M2<T>& A, const M2<T>& B) {
  return {A.a * B.a + A.b * B.c, A.a * B.b + A.b * B.d, A.c * B.a + A.d * B.c, A.c * B.b + A.d * B.d};
}
template <class T> V2<T> operator*(const M2<T>& A, const V2<T>& u) {
  return {A.a * u.x + A.b * u.y, A.c * u.x + A.d * u.y};
}
template <class T> requires(!std::is_same_v<T, double>)
V2<T> operator*(const M2<T>& A, const V2<double>& u) {
  return {A.a * u.x + A.b * u.y, A.c * u.x + A.d * u.y};
}
template <class T> M2<T> transpose(const M2<T>& A) { return {A.a, A.c, A.b, A.d}; }
template <class T> T det(const M2<T>& A) { return A.a * A.d - A.b * A.c; }
template <class T> T trace(const M2<T>& A) { return A.a + A.d; }
template <class T> M2<T> inverse(const M2<T>& A, const T& detA) {
  T i = 1.0 / detA;
  return {i * A.d, -(i * A.b), -(i * A.c), i * A.a};
}

// clang-format on
}  // namespace asperity::poro
