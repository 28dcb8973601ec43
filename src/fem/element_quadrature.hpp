#pragma once
// The quadrature of an element: split at the property stations inside it (the
// properties are linear between stations), kGaussPoints Gauss-Legendre points
// on each piece. Calls f(x, weight, piece_start, piece_end) for every point;
// the element matrices, the axial element and the structural operator all
// integrate this way.
#include <vector>

#include "fem/gauss_quadrature.hpp"
#include "model/blade_properties.hpp"

namespace imra::fem {

// Integrands are polynomials of degree <= 7 on each piece between property
// stations (exact with 4 points); trigonometric functions of the twist are not
// polynomial, so 6 points are used.
inline constexpr int kGaussPoints = 6;

template <typename F>
void for_each_quadrature_point(const model::BladeProperties& blade, double x0, double x1, F&& f) {
  std::vector<double> cuts{x0};
  for (double b : blade.breakpoints(x0, x1)) cuts.push_back(b);
  cuts.push_back(x1);
  const QuadratureRule& q = gauss_legendre(kGaussPoints);
  for (size_t piece = 1; piece < cuts.size(); ++piece) {
    const double a = cuts[piece - 1], b = cuts[piece];
    for (size_t g = 0; g < q.points.size(); ++g) f(a + (b - a) * q.points[g], (b - a) * q.weights[g], a, b);
  }
}

}  // namespace imra::fem
