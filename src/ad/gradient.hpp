#pragma once
// Gradient<N>: a value with its first derivatives in N directions (forward-mode
// automatic differentiation), for the local linearizations of the implicit
// inertia and aerodynamic operators (doc/theory/blade-equations.md,
// "Linearization by local derivatives").
//
// It does what ceres::Jet<double, N> does, with two differences that matter
// for speed in the operators' small, branchy functions: the derivatives are a
// plain array and every operation is an inline loop the compiler unrolls and
// vectorises (Jet's Eigen vectors of odd sizes went through out-of-line loops,
// doc/benchmarks.md), and the constructor from a double is implicit, so that
// Gradient nests inside Dual (ad/dual_number.hpp) and takes literals.
//
// Rules (f a function of one argument, x = a + v e):
//   f(x) = f(a) + f'(a) v e;   x y: a_x a_y + (a_x v_y + v_x a_y) e;
//   x / y: a_x / a_y + (v_x - (a_x / a_y) v_y) / a_y e;
//   atan2(y, x): d = (x dy - y dx) / (x^2 + y^2).
#include <cmath>

namespace imra::ad {

template <int N>
struct Gradient {
  double a = 0.0;  // value
  double v[N];     // derivatives

  Gradient() : a(0.0) { zero(); }
  Gradient(double x) : a(x) { zero(); }  // NOLINT: implicit, like a literal
  // The independent variable of direction i, at value x.
  static Gradient variable(double x, int i) {
    Gradient g(x);
    g.v[i] = 1.0;
    return g;
  }
  void zero() {
    for (int i = 0; i < N; ++i) v[i] = 0.0;
  }

  Gradient& operator+=(const Gradient& o) {
    a += o.a;
    for (int i = 0; i < N; ++i) v[i] += o.v[i];
    return *this;
  }
  Gradient& operator-=(const Gradient& o) {
    a -= o.a;
    for (int i = 0; i < N; ++i) v[i] -= o.v[i];
    return *this;
  }
  Gradient& operator*=(const Gradient& o) {
    for (int i = 0; i < N; ++i) v[i] = a * o.v[i] + v[i] * o.a;
    a *= o.a;
    return *this;
  }
  Gradient& operator/=(const Gradient& o) {
    const double inv = 1.0 / o.a, q = a * inv;
    for (int i = 0; i < N; ++i) v[i] = (v[i] - q * o.v[i]) * inv;
    a = q;
    return *this;
  }
  Gradient& operator+=(double s) {
    a += s;
    return *this;
  }
  Gradient& operator-=(double s) {
    a -= s;
    return *this;
  }
  Gradient& operator*=(double s) {
    a *= s;
    for (int i = 0; i < N; ++i) v[i] *= s;
    return *this;
  }
};

template <int N>
inline Gradient<N> operator+(Gradient<N> x, const Gradient<N>& y) {
  return x += y;
}
template <int N>
inline Gradient<N> operator-(Gradient<N> x, const Gradient<N>& y) {
  return x -= y;
}
template <int N>
inline Gradient<N> operator-(Gradient<N> x) {
  x.a = -x.a;
  for (int i = 0; i < N; ++i) x.v[i] = -x.v[i];
  return x;
}
template <int N>
inline Gradient<N> operator*(Gradient<N> x, const Gradient<N>& y) {
  return x *= y;
}
template <int N>
inline Gradient<N> operator/(Gradient<N> x, const Gradient<N>& y) {
  return x /= y;
}
template <int N>
inline Gradient<N> operator+(Gradient<N> x, double s) {
  return x += s;
}
template <int N>
inline Gradient<N> operator+(double s, Gradient<N> x) {
  return x += s;
}
template <int N>
inline Gradient<N> operator-(Gradient<N> x, double s) {
  return x -= s;
}
template <int N>
inline Gradient<N> operator-(double s, Gradient<N> x) {
  x.a = s - x.a;
  for (int i = 0; i < N; ++i) x.v[i] = -x.v[i];
  return x;
}
template <int N>
inline Gradient<N> operator*(Gradient<N> x, double s) {
  return x *= s;
}
template <int N>
inline Gradient<N> operator*(double s, Gradient<N> x) {
  return x *= s;
}
template <int N>
inline Gradient<N> operator/(Gradient<N> x, double s) {
  return x *= 1.0 / s;
}
template <int N>
inline Gradient<N> operator/(double s, const Gradient<N>& x) {
  Gradient<N> r;
  r.a = s / x.a;
  const double d = -r.a / x.a;
  for (int i = 0; i < N; ++i) r.v[i] = d * x.v[i];
  return r;
}

// f(x) with f(a) = value and f'(a) = slope.
template <int N>
inline Gradient<N> chain(const Gradient<N>& x, double value, double slope) {
  Gradient<N> r;
  r.a = value;
  for (int i = 0; i < N; ++i) r.v[i] = slope * x.v[i];
  return r;
}
template <int N>
inline Gradient<N> sqrt(const Gradient<N>& x) {
  const double s = std::sqrt(x.a);
  return chain(x, s, 0.5 / s);
}
template <int N>
inline Gradient<N> sin(const Gradient<N>& x) {
  return chain(x, std::sin(x.a), std::cos(x.a));
}
template <int N>
inline Gradient<N> cos(const Gradient<N>& x) {
  return chain(x, std::cos(x.a), -std::sin(x.a));
}
template <int N>
inline Gradient<N> atan(const Gradient<N>& x) {
  return chain(x, std::atan(x.a), 1.0 / (1.0 + x.a * x.a));
}
// |x|: the branch of the scalar part (slope +1 at 0, as ceres::abs).
template <int N>
inline Gradient<N> abs(const Gradient<N>& x) {
  return x.a < 0.0 ? -x : x;
}
template <int N>
inline Gradient<N> atan2(const Gradient<N>& y, const Gradient<N>& x) {
  Gradient<N> r;
  r.a = std::atan2(y.a, x.a);
  const double inv = 1.0 / (x.a * x.a + y.a * y.a), cy = x.a * inv, cx = -y.a * inv;
  for (int i = 0; i < N; ++i) r.v[i] = cy * y.v[i] + cx * x.v[i];
  return r;
}

}  // namespace imra::ad
