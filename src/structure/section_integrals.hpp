// section_integrals.hpp -- exact area moments of section patches:
// moment(p, q) = double integral of y0^p z0^q dA, and the ten integrals
// I1..I10 of Celi 1992 Eq. 27 (corrected), summed per material (Eqs. 59-61).
//
//   I1 = 1,  I2 = y0,  I3 = z0,  I4 = y0^2,  I5 = y0 z0,  I6 = z0^2,
//   I7 = y0^3,  I8 = y0^2 z0,  I9 = y0 z0^2,  I10 = z0^3
// (the printed Eq. 27 gives I9 = z0^3; it must be y0 z0^2: the cubic monomials are four).
//
// Rectangles use the closed form; polygons a triangle fan from the origin
// (equivalent to Green's theorem, edge by edge), exact for any p, q >= 0 up to
// round-off.  Derivation: doc/theory/structure-section-integrals.md.
#pragma once

#include <array>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "ad/scalar_part.hpp"
#include "structure/section_geometry.hpp"

namespace imra::structure {

namespace detail {

template <typename T>
T integer_power(const T& x, int n) {
  T r(1.0);
  for (int i = 0; i < n; ++i) r = r * x;
  return r;
}

inline double binomial(int n, int k) {
  double r = 1.0;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

inline double factorial(int n) {
  double r = 1.0;
  for (int i = 2; i <= n; ++i) r *= i;
  return r;
}

}  // namespace detail

/// Closed form: (y_max^{p+1} - y_min^{p+1})/(p+1) * (z_max^{q+1} - z_min^{q+1})/(q+1).
template <typename T>
T rectangle_moment(const T& y_min, const T& y_max, const T& z_min, const T& z_max, int p, int q) {
  using detail::integer_power;
  return (integer_power(y_max, p + 1) - integer_power(y_min, p + 1)) / T(p + 1.0) *
         (integer_power(z_max, q + 1) - integer_power(z_min, q + 1)) / T(q + 1.0);
}

/// Exact moment of a simple polygon with vertices (y[i], z[i]), either orientation.
/// Sum over the fan triangles (0, P_i, P_i+1) of
///   D_i p! q!/(p+q+2)!  sum_{k=0..p} sum_{l=0..q} C(k+l, l) C(p+q-k-l, q-l)
///                        y_i^k y_{i+1}^{p-k} z_i^l z_{i+1}^{q-l},
/// D_i = y_i z_{i+1} - y_{i+1} z_i; the result is multiplied by the sign of the
/// signed area (chosen from the scalar part for Jet arguments).
template <typename T>
T polygon_moment(const std::vector<T>& y, const std::vector<T>& z, int p, int q) {
  using detail::binomial;
  using detail::integer_power;
  const std::size_t n = y.size();
  T sum(0.0), area2(0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    const T D = y[i] * z[j] - y[j] * z[i];
    area2 = area2 + D;
    T inner(0.0);
    for (int k = 0; k <= p; ++k) {
      for (int l = 0; l <= q; ++l) {
        const double w = binomial(k + l, l) * binomial(p + q - k - l, q - l);
        inner = inner + w * integer_power(y[i], k) * integer_power(y[j], p - k) * integer_power(z[i], l) *
                            integer_power(z[j], q - l);
      }
    }
    sum = sum + D * inner;
  }
  const double c = detail::factorial(p) * detail::factorial(q) / detail::factorial(p + q + 2);
  return (ad::scalar_part(area2) < 0.0 ? -c : c) * sum;
}

double moment(const RectanglePatch& r, int p, int q);
double moment(const PolygonPatch& g, int p, int q);
double moment(const SectionPatch& s, int p, int q);
/// Sum over all patches.
double moment(const CrossSection& s, int p, int q);
/// Sum over the patches of one material.
double moment(const CrossSection& s, int material, int p, int q);

/// The ten integrals of Eq. 27 for one portion of the section.
struct SectionIntegrals {
  /// (p, q) of I1..I10, in order.
  static constexpr std::array<std::pair<int, int>, 10> exponents{
      {{0, 0}, {1, 0}, {0, 1}, {2, 0}, {1, 1}, {0, 2}, {3, 0}, {2, 1}, {1, 2}, {0, 3}}};

  std::array<double, 10> values{};

  /// I_i with the paper's 1-based index, 1 <= i <= 10 (throws std::out_of_range).
  double I(int i) const;
  SectionIntegrals& operator+=(const SectionIntegrals& o);
};

SectionIntegrals section_integrals(const SectionPatch& s);
/// Whole section.
SectionIntegrals section_integrals(const CrossSection& s);
/// Eqs. 59-61 bookkeeping: I^j_i for each material j present in the section.
std::map<int, SectionIntegrals> section_integrals_by_material(const CrossSection& s);

}  // namespace imra::structure
