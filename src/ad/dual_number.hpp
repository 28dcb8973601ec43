#pragma once
// A small forward-mode dual number Dual<T, N> = value + N first derivatives,
// constructible from double and nestable (T = Dual, ceres::Jet, ad::Gradient).
// Kept beside ceres::Jet because Jet's constructor from a double is explicit, so
// nested Jets cannot be built from literals; Dual's is implicit, like a literal.
// The fully implicit structural operator uses Dual<Dual<double, 9>, 9> for the
// exact first and second derivatives of the generalised strains with respect to
// the local kinematic variables (Eqs. 28-39, doc/theory/structural-operator.md);
// the inertia operator's time derivatives are a Dual<Dual<T, 1>, 1> (ad/time_jet.hpp).
#include <Eigen/Core>
#include <array>
#include <cmath>

namespace imra::ad {

template <typename T, int N>
struct Dual {
  T a{};                 // value
  std::array<T, N> v{};  // derivatives

  Dual() : a(0.0) { v.fill(T(0.0)); }
  Dual(double x) : a(x) { v.fill(T(0.0)); }           // NOLINT: implicit, like a literal
  Dual(const T& x) requires(!std::is_same_v<T, double>) : a(x) { v.fill(T(0.0)); }  // NOLINT
  static Dual variable(const T& x, int i) {
    Dual d(x);
    d.v[static_cast<size_t>(i)] = T(1.0);
    return d;
  }

  Dual& operator+=(const Dual& o) { a += o.a; for (int i = 0; i < N; ++i) v[i] += o.v[i]; return *this; }
  Dual& operator-=(const Dual& o) { a -= o.a; for (int i = 0; i < N; ++i) v[i] -= o.v[i]; return *this; }
  Dual& operator*=(const Dual& o) { *this = *this * o; return *this; }
  Dual& operator/=(const Dual& o) { *this = *this / o; return *this; }
};

template <typename T, int N>
Dual<T, N> operator+(Dual<T, N> x, const Dual<T, N>& y) { return x += y; }
template <typename T, int N>
Dual<T, N> operator-(Dual<T, N> x, const Dual<T, N>& y) { return x -= y; }
template <typename T, int N>
Dual<T, N> operator-(const Dual<T, N>& x) {
  Dual<T, N> r;
  r.a = -x.a;
  for (int i = 0; i < N; ++i) r.v[i] = -x.v[i];
  return r;
}
template <typename T, int N>
Dual<T, N> operator*(const Dual<T, N>& x, const Dual<T, N>& y) {
  Dual<T, N> r;
  r.a = x.a * y.a;
  for (int i = 0; i < N; ++i) r.v[i] = x.a * y.v[i] + x.v[i] * y.a;
  return r;
}
template <typename T, int N>
Dual<T, N> operator/(const Dual<T, N>& x, const Dual<T, N>& y) {
  Dual<T, N> r;
  const T inv = T(1.0) / y.a;
  r.a = x.a * inv;
  for (int i = 0; i < N; ++i) r.v[i] = (x.v[i] - r.a * y.v[i]) * inv;
  return r;
}
// Mixed operations with plain numbers.
template <typename T, int N>
Dual<T, N> operator*(double s, Dual<T, N> x) {
  x.a *= s;
  for (int i = 0; i < N; ++i) x.v[i] *= s;
  return x;
}
template <typename T, int N>
Dual<T, N> operator*(Dual<T, N> x, double s) { return s * x; }
template <typename T, int N>
Dual<T, N> operator+(Dual<T, N> x, double s) { x.a += s; return x; }
template <typename T, int N>
Dual<T, N> operator+(double s, Dual<T, N> x) { x.a += s; return x; }
template <typename T, int N>
Dual<T, N> operator-(Dual<T, N> x, double s) { x.a -= s; return x; }
template <typename T, int N>
Dual<T, N> operator-(double s, const Dual<T, N>& x) { return Dual<T, N>(s) - x; }

// Elementary functions (chain rule); `using std::sqrt` then ADL reaches T's own.
template <typename T, int N>
Dual<T, N> chain(const Dual<T, N>& x, const T& f, const T& df) {
  Dual<T, N> r;
  r.a = f;
  for (int i = 0; i < N; ++i) r.v[i] = df * x.v[i];
  return r;
}
template <typename T, int N>
Dual<T, N> sqrt(const Dual<T, N>& x) {
  using std::sqrt;
  const T s = sqrt(x.a);
  return chain(x, s, T(0.5) / s);
}
template <typename T, int N>
Dual<T, N> sin(const Dual<T, N>& x) {
  using std::cos;
  using std::sin;
  return chain(x, T(sin(x.a)), T(cos(x.a)));
}
template <typename T, int N>
Dual<T, N> cos(const Dual<T, N>& x) {
  using std::cos;
  using std::sin;
  return chain(x, T(cos(x.a)), T(-sin(x.a)));
}

}  // namespace imra::ad

namespace Eigen {
template <typename T, int N>
struct NumTraits<imra::ad::Dual<T, N>> : NumTraits<double> {
  using Real = imra::ad::Dual<T, N>;
  using NonInteger = Real;
  using Nested = Real;
  using Literal = Real;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1, ReadCost = 1, AddCost = 3, MulCost = 3 };
};
}  // namespace Eigen
