#pragma once
// Polynomials in the cross-section coordinates (y0, z0) up to total degree 8,
// with coefficients of any scalar type: the strains, stresses and the
// integrands of the section resultants of the fully implicit path are such
// polynomials (Eqs. 17-20, 25), integrated exactly with the section moments
// int y0^p z0^q dA (Eqs. 26-27, extended to degree 8 for warping).
#include <algorithm>
#include <array>

namespace imra::structure {

inline constexpr int kPolyDegree = 8;
inline constexpr int kPolyTerms = (kPolyDegree + 1) * (kPolyDegree + 2) / 2;  // 45

// Index of y0^p z0^q, grouped by total degree d = p + q.
constexpr int poly_index(int p, int q) {
  const int d = p + q;
  return d * (d + 1) / 2 + q;
}

// D is the highest degree the polynomial can hold (products must stay within
// it); the coefficient array is sized for it, so low-degree uses stay small.
template <typename T, int D = kPolyDegree>
struct SectionPolynomial {
  static constexpr int kTerms = (D + 1) * (D + 2) / 2;
  std::array<T, kTerms> c{};
  int degree = 0;  // highest total degree present

  SectionPolynomial() { c.fill(T(0.0)); }
  static SectionPolynomial constant(const T& a) {
    SectionPolynomial r;
    r.c[0] = a;
    return r;
  }
  static SectionPolynomial monomial(const T& a, int p, int q) {
    SectionPolynomial r;
    r.c[static_cast<size_t>(poly_index(p, q))] = a;
    r.degree = p + q;
    return r;
  }
  T evaluate(double y, double z) const {
    T s = T(0.0);
    for (int d = 0; d <= degree; ++d)
      for (int q = 0; q <= d; ++q) {
        double m = 1.0;
        for (int i = 0; i < d - q; ++i) m *= y;
        for (int i = 0; i < q; ++i) m *= z;
        s += c[static_cast<size_t>(poly_index(d - q, q))] * m;
      }
    return s;
  }
};

template <typename T, int D>
SectionPolynomial<T, D> operator+(SectionPolynomial<T, D> a, const SectionPolynomial<T, D>& b) {
  const int n = (std::max(a.degree, b.degree) + 1) * (std::max(a.degree, b.degree) + 2) / 2;
  for (int i = 0; i < n; ++i) a.c[static_cast<size_t>(i)] += b.c[static_cast<size_t>(i)];
  a.degree = std::max(a.degree, b.degree);
  return a;
}
template <typename T, int D>
SectionPolynomial<T, D> operator-(SectionPolynomial<T, D> a, const SectionPolynomial<T, D>& b) {
  const int n = (std::max(a.degree, b.degree) + 1) * (std::max(a.degree, b.degree) + 2) / 2;
  for (int i = 0; i < n; ++i) a.c[static_cast<size_t>(i)] -= b.c[static_cast<size_t>(i)];
  a.degree = std::max(a.degree, b.degree);
  return a;
}
template <typename T, int D, typename S>
SectionPolynomial<T, D> operator*(const S& s, SectionPolynomial<T, D> a) {
  const int n = (a.degree + 1) * (a.degree + 2) / 2;
  for (int i = 0; i < n; ++i) a.c[static_cast<size_t>(i)] = a.c[static_cast<size_t>(i)] * s;
  return a;
}
template <typename T, int D>
SectionPolynomial<T, D> operator*(const SectionPolynomial<T, D>& a, const SectionPolynomial<T, D>& b) {
  SectionPolynomial<T, D> r;
  r.degree = a.degree + b.degree;  // callers stay within kPolyDegree
  for (int da = 0; da <= a.degree; ++da)
    for (int qa = 0; qa <= da; ++qa) {
      const T& ca = a.c[static_cast<size_t>(poly_index(da - qa, qa))];
      for (int db = 0; db <= b.degree; ++db)
        for (int qb = 0; qb <= db; ++qb)
          r.c[static_cast<size_t>(poly_index(da - qa + db - qb, qa + qb))] += ca * b.c[static_cast<size_t>(poly_index(db - qb, qb))];
    }
  return r;
}

// Exact integral given moments[poly_index(p, q)] = int y0^p z0^q dA (times a modulus).
template <typename T, int D>
T integrate(const SectionPolynomial<T, D>& a, const std::array<double, kPolyTerms>& moments) {
  T s = T(0.0);
  const int n = (a.degree + 1) * (a.degree + 2) / 2;
  for (int i = 0; i < n; ++i) s += a.c[static_cast<size_t>(i)] * moments[static_cast<size_t>(i)];
  return s;
}

}  // namespace imra::structure
