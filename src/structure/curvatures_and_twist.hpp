// curvatures_and_twist.hpp -- curvatures kappa_y, kappa_z and twist tau of the
// deformed elastic axis from [S] and [S],x (Celi 1992, Eq. 14, corrected).
//
// The deformed triad turns along the span as  e'_i,x = k x e'_i  with the
// curvature vector k = tau e'_x + k_y e'_y + k_z e'_z.  Then
//     e'_x,x = kappa_y e'_y + kappa_z e'_z,
//     kappa_y = e'_y . e'_x,x = -e'_x . e'_y,x = +k_z   (lag curvature,  ~ +v'')
//     kappa_z = e'_z . e'_x,x = -e'_x . e'_z,x = -k_y   (flap curvature, ~ +w'')
//     tau     = e'_z . e'_y,x = -e'_y . e'_z,x = +k_x   (twist,  ~ phi' + v''w')
// kappa_y is the curvature of the axis in the e'_y (lag, in-plane) direction
// and kappa_z in the e'_z (flap) direction; both are positive when the axis
// bends toward +y, +z.  The axial strain of a fibre at (y0, z0) is then
// e - y0 kappa_y - z0 kappa_z + ...  The printed Eq. 14 signs of kappa are
// right; its tau = -e'_y . e'_y,x vanishes identically and is replaced by
// e'_z . e'_y,x.  Small-deflection limits (theta_x = phi, u' = O(eps^2)):
//     kappa_y = v'' + phi w'' + O(eps^3),  kappa_z = w'' - phi v'' + O(eps^3),
//     tau = phi' + v''w' + O(eps^4).
// See doc/theory/structure-coordinate-transformation.md.
#pragma once

#include "structure/coordinate_transformation.hpp"

namespace imra::structure {

template <typename T>
struct CurvaturesAndTwist {
  T kappa_y;  ///< lag curvature  e'_y . e'_x,x  (~ v'')
  T kappa_z;  ///< flap curvature e'_z . e'_x,x  (~ w'')
  T tau;      ///< twist          e'_z . e'_y,x  (~ phi' + v''w')
};

/// Eq. 14 (corrected):
///   kappa_y = -(S11 S21,x + S12 S22,x + S13 S23,x)
///   kappa_z = -(S11 S31,x + S12 S32,x + S13 S33,x)
///   tau     =   S31 S21,x + S32 S22,x + S33 S23,x
template <typename T>
CurvaturesAndTwist<T> curvatures_and_twist(const Matrix3<T>& S, const Matrix3<T>& S_x) {
  CurvaturesAndTwist<T> c;
  c.kappa_y = -(S(0, 0) * S_x(1, 0) + S(0, 1) * S_x(1, 1) + S(0, 2) * S_x(1, 2));
  c.kappa_z = -(S(0, 0) * S_x(2, 0) + S(0, 1) * S_x(2, 1) + S(0, 2) * S_x(2, 2));
  c.tau = S(2, 0) * S_x(1, 0) + S(2, 1) * S_x(1, 1) + S(2, 2) * S_x(1, 2);
  return c;
}

/// Convenience: kappa_y, kappa_z, tau at a station from the displacement slopes.
template <typename T>
CurvaturesAndTwist<T> curvatures_and_twist(const AxisKinematics<T>& k) {
  const TransformationAndRate<T> s = coordinate_transformation_with_rate(k);
  return curvatures_and_twist(s.S, s.S_x);
}

/// The same quantities from the Euler-angle rates (body rates of the sequence
/// R_x R_y R_z):  k_x = theta_x' - theta_z' sin(theta_y),
///                k_y = theta_y' cos(theta_x) + theta_z' cos(theta_y) sin(theta_x),
///                k_z = -theta_y' sin(theta_x) + theta_z' cos(theta_y) cos(theta_x);
/// kappa_y = k_z, kappa_z = -k_y, tau = k_x.  An independent route used by the
/// tests; also the cheapest way to get the three numbers.
template <typename T>
CurvaturesAndTwist<T> curvatures_and_twist_from_euler_rates(const EulerAngleTerms<T>& e) {
  CurvaturesAndTwist<T> c;
  c.tau = e.rate_x - e.rate_z * e.sy;
  c.kappa_z = -(e.rate_y * e.cx + e.rate_z * e.cy * e.sx);
  c.kappa_y = -e.rate_y * e.sx + e.rate_z * e.cy * e.cx;
  return c;
}

}  // namespace imra::structure
