#pragma once
// Element interpolation (Eq. 47 of the paper): Hermite cubics for lag v and
// flap w (displacement and slope at both nodes), quadratic Lagrange for the
// torsion phi (root, mid and tip node of the element).
#include <array>

namespace imra::fem {

// Values and x-derivatives of the four Hermite cubics on an element of length
// l at local coordinate xi in [0, 1]; dof order (q1, q1', q2, q2').
struct HermiteValues {
  std::array<double, 4> h, dh, d2h;
};
HermiteValues hermite_cubic(double xi, double l);

// Quadratic Lagrange functions with nodes at xi = 0, 1/2, 1; dof order (phi1, phim, phi2).
struct QuadraticValues {
  std::array<double, 3> n, dn;
};
QuadraticValues lagrange_quadratic(double xi, double l);

}  // namespace imra::fem
