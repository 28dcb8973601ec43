// coordinate_transformation.hpp -- the exact transformation [S] between the
// undeformed and the deformed blade triads (Celi 1992, Eqs. 12-13, corrected)
// and its exact spanwise derivative [S],x.
//
// Conventions (doc/theory/structure-coordinate-transformation.md):
//  * rows of [S] are the deformed unit vectors e'_x, e'_y, e'_z written in the
//    undeformed triad e_x, e_y, e_z:  e'_i = S_ij e_j  (Eq. 12);
//  * [S] is the lag-flap-torsion Euler sequence
//        [S] = R_x(theta_x) R_y(theta_y) R_z(theta_z),
//    first theta_z about e_z (lag), then theta_y about the once-rotated y axis
//    (flap; theta_y < 0 for w' > 0), last theta_x about the deformed tangent;
//  * with a = 1 + u', b = v', c = w', L1 = sqrt(a^2 + b^2), L = sqrt(a^2 + b^2 + c^2):
//        cos theta_z = a/L1, sin theta_z = b/L1,
//        cos theta_y = L1/L, sin theta_y = -c/L       (positive cosines: the
//    printed Eq. 13 has spurious minus signs and v'^2 instead of v'),
//    so that the first row of [S] is the unit tangent (a, b, c)/L;
//  * theta_x is the third Euler angle.  With AxisKinematics as given,
//    theta_x = phi, the elastic torsion: [S] is then the triad of the deformed
//    *reference* axes, which coincide with e_x, e_y, e_z when the blade is
//    undeformed.  The cross-section principal axes (eta, zeta) are obtained by
//    one more rotation theta_G about e'_x; since rotations about the same axis
//    add, that triad is [S] with theta_x = theta_G + phi (with_geometric_pitch).
//    phi is an Euler angle, not the integral of the twist rate: the twist is
//    tau = phi' + theta_z' w'/L = phi' + v''w' + O(eps^4) (Eq. 5's kinematic term).
//
// The sequence is singular only when L1 = 0 (tangent along +-e_z), which a
// blade never reaches.  No branches on values: the functions are smooth and can
// be evaluated with ceres::Jet scalars.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace imra::structure {

template <typename T>
using Matrix3 = Eigen::Matrix<T, 3, 3>;

/// Axial, lag, flap slopes and torsion at one blade station, with their
/// spanwise derivatives: the arguments of [S] and of [S],x.
template <typename T>
struct AxisKinematics {
  T u_x{0.0};    ///< u'  (axial displacement slope)
  T u_xx{0.0};   ///< u''
  T v_x{0.0};    ///< v'  (lag slope)
  T v_xx{0.0};   ///< v''
  T w_x{0.0};    ///< w'  (flap slope)
  T w_xx{0.0};   ///< w''
  T phi{0.0};    ///< theta_x: the third Euler angle (elastic torsion phi, or theta_G + phi)
  T phi_x{0.0};  ///< theta_x'
};

/// Kinematics of the principal-axis triad: theta_x = theta_G + phi, theta_x' =
/// theta_G' + phi'.  coordinate_transformation(with_geometric_pitch(k, tG, tG_x))
/// is R_x(theta_G) [S].  Its twist is tau + theta_G' (the built-in twist rate).
template <typename T>
AxisKinematics<T> with_geometric_pitch(AxisKinematics<T> k, const T& theta_G, const T& theta_G_x) {
  k.phi = k.phi + theta_G;
  k.phi_x = k.phi_x + theta_G_x;
  return k;
}

/// Sines, cosines and spanwise rates of the three Euler angles of [S].
template <typename T>
struct EulerAngleTerms {
  T cx, sx, cy, sy, cz, sz;  ///< cos/sin of theta_x, theta_y, theta_z
  T rate_x, rate_y, rate_z;  ///< theta_x', theta_y', theta_z'
};

/// The Euler-angle terms of Eq. 13 (corrected) and their rates by the chain rule:
///   theta_z = atan2(b, a)   ->  theta_z' = (a b' - b a') / L1^2
///   theta_y = -atan2(c, L1) ->  theta_y' = (c L1' - L1 c') / L^2,  L1' = (a a' + b b') / L1
///   theta_x' = phi'
/// with a = 1 + u', a' = u'', b = v', b' = v'', c = w', c' = w''.
template <typename T>
EulerAngleTerms<T> euler_angle_terms(const AxisKinematics<T>& k) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T a = T(1.0) + k.u_x;
  const T& b = k.v_x;
  const T& c = k.w_x;
  const T L1sq = a * a + b * b;
  const T L1 = sqrt(L1sq);
  const T Lsq = L1sq + c * c;
  const T L = sqrt(Lsq);
  const T L1_x = (a * k.u_xx + b * k.v_xx) / L1;

  EulerAngleTerms<T> e;
  e.cx = cos(k.phi);
  e.sx = sin(k.phi);
  e.cy = L1 / L;
  e.sy = -c / L;
  e.cz = a / L1;
  e.sz = b / L1;
  e.rate_x = k.phi_x;
  e.rate_y = (c * L1_x - L1 * k.w_xx) / Lsq;
  e.rate_z = (a * k.v_xx - b * k.u_xx) / L1sq;
  return e;
}

/// [S] from the Euler-angle terms: Eq. 12 elements (the printed element
/// formulas are correct; only Eq. 13 is damaged).
template <typename T>
Matrix3<T> coordinate_transformation(const EulerAngleTerms<T>& e) {
  Matrix3<T> S;
  S(0, 0) = e.cy * e.cz;
  S(0, 1) = e.cy * e.sz;
  S(0, 2) = -e.sy;
  S(1, 0) = e.sx * e.sy * e.cz - e.cx * e.sz;
  S(1, 1) = e.cx * e.cz + e.sx * e.sy * e.sz;
  S(1, 2) = e.sx * e.cy;
  S(2, 0) = e.cx * e.sy * e.cz + e.sx * e.sz;
  S(2, 1) = e.cx * e.sy * e.sz - e.sx * e.cz;
  S(2, 2) = e.cx * e.cy;
  return S;
}

/// [S](u', v', w', theta_x), Celi 1992 Eqs. 12-13 with the corrections listed
/// at the top of this file.  Only u_x, v_x, w_x, phi of k are used.
template <typename T>
Matrix3<T> coordinate_transformation(const AxisKinematics<T>& k) {
  return coordinate_transformation(euler_angle_terms(k));
}

/// [S],x from the Euler-angle terms: each element of Eq. 12 differentiated by
/// the product rule with cos' = -sin * rate, sin' = cos * rate.
template <typename T>
Matrix3<T> coordinate_transformation_x(const EulerAngleTerms<T>& e) {
  const T& cx = e.cx;
  const T& sx = e.sx;
  const T& cy = e.cy;
  const T& sy = e.sy;
  const T& cz = e.cz;
  const T& sz = e.sz;
  const T& wx = e.rate_x;
  const T& wy = e.rate_y;
  const T& wz = e.rate_z;
  // Rates of the sines and cosines.
  const T cx_x = -sx * wx, sx_x = cx * wx;
  const T cy_x = -sy * wy, sy_x = cy * wy;
  const T cz_x = -sz * wz, sz_x = cz * wz;

  Matrix3<T> D;
  D(0, 0) = cy_x * cz + cy * cz_x;
  D(0, 1) = cy_x * sz + cy * sz_x;
  D(0, 2) = -sy_x;
  D(1, 0) = sx_x * sy * cz + sx * sy_x * cz + sx * sy * cz_x - cx_x * sz - cx * sz_x;
  D(1, 1) = cx_x * cz + cx * cz_x + sx_x * sy * sz + sx * sy_x * sz + sx * sy * sz_x;
  D(1, 2) = sx_x * cy + sx * cy_x;
  D(2, 0) = cx_x * sy * cz + cx * sy_x * cz + cx * sy * cz_x + sx_x * sz + sx * sz_x;
  D(2, 1) = cx_x * sy * sz + cx * sy_x * sz + cx * sy * sz_x - sx_x * cz - sx * cz_x;
  D(2, 2) = cx_x * cy + cx * cy_x;
  return D;
}

/// [S],x = d[S]/dx = dS/du' u'' + dS/dv' v'' + dS/dw' w'' + dS/dtheta_x theta_x'
/// (analytic chain rule; uses all eight members of k).
template <typename T>
Matrix3<T> coordinate_transformation_x(const AxisKinematics<T>& k) {
  return coordinate_transformation_x(euler_angle_terms(k));
}

/// [S] and [S],x together (one evaluation of the Euler-angle terms).
template <typename T>
struct TransformationAndRate {
  Matrix3<T> S;
  Matrix3<T> S_x;
};

template <typename T>
TransformationAndRate<T> coordinate_transformation_with_rate(const AxisKinematics<T>& k) {
  const EulerAngleTerms<T> e = euler_angle_terms(k);
  return {coordinate_transformation(e), coordinate_transformation_x(e)};
}

}  // namespace imra::structure
