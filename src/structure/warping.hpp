// warping.hpp -- cross-sectional warping functions phi~(y0, z0) per unit twist
// (Celi 1992 Eqs. 15, 62-63).
//
// The position of a section point after deformation is (Eq. 15)
//     R = (x + u) e_x + v e_y + w e_z + tau phi~(y0, z0) e'_x + y0 e'_y + z0 e'_z,
// so the axial warping displacement is tau phi~ with tau the twist
// (right-handed about e'_x, positive nose up).  A warping function here is
// any type W with
//     template <class T> T value(const T& y0, const T& z0) const;
//     template <class T> T d_dy(const T& y0, const T& z0) const;
//     template <class T> T d_dz(const T& y0, const T& z0) const;
// (concept WarpingFunction), plus its expansion in monomials y0^p z0^q
// (polynomial_terms) for the section-integral bookkeeping of the implicit path.
//
// Eq. 62: phi~ = beta y0 z0.  For a thin-walled rectangular box with wall
// mid-line width c (along y0), height h (along z0), horizontal-wall thickness
// t1 and vertical-wall thickness t2, the Saint-Venant free-warping function is
// exactly bilinear on the wall mid-lines, with (derived in
// doc/theory/structure-warping.md)
//     beta = (h t1 - c t2) / (h t1 + c t2).
// It vanishes for c t2 = h t1.  Its sign is OPPOSITE to the reading notes'
// (c t2 - h t1)/(c t2 + h t1): that form corresponds to the opposite sign of
// the warping term in R (or a section frame with y toward the trailing edge);
// with this project's frame and Eq. 15 as written, beta -> +1 when the
// vertical walls vanish (t2 -> 0) and -> -1 when the horizontal walls vanish.
#pragma once

#include <concepts>
#include <stdexcept>
#include <vector>

#include "structure/section_geometry.hpp"
#include "structure/section_integrals.hpp"

namespace imra::structure {

template <typename W, typename T>
concept WarpingFunction = requires(const W& w, const T& y, const T& z) {
  { w.value(y, z) } -> std::same_as<T>;
  { w.d_dy(y, z) } -> std::same_as<T>;
  { w.d_dz(y, z) } -> std::same_as<T>;
};

/// One term c y0^p z0^q of a polynomial warping function.
struct WarpingMonomial {
  int p = 0, q = 0;
  double coefficient = 0.0;
};

/// phi~ = 0 (Bernoulli-Euler sections stay plane).
struct NoWarping {
  template <typename T>
  T value(const T&, const T&) const { return T(0.0); }
  template <typename T>
  T d_dy(const T&, const T&) const { return T(0.0); }
  template <typename T>
  T d_dz(const T&, const T&) const { return T(0.0); }
  std::vector<WarpingMonomial> polynomial_terms() const { return {}; }
};

/// Eq. 62: phi~ = beta y0 z0,  d/dy0 = beta z0,  d/dz0 = beta y0.
struct BilinearWarping {
  double beta = 0.0;
  template <typename T>
  T value(const T& y0, const T& z0) const { return beta * y0 * z0; }
  template <typename T>
  T d_dy(const T&, const T& z0) const { return beta * z0; }
  template <typename T>
  T d_dz(const T& y0, const T&) const { return beta * y0; }
  std::vector<WarpingMonomial> polynomial_terms() const { return {{1, 1, beta}}; }
};

/// Eq. 63 (corrected and re-derived): beta = (h t1 - c t2)/(h t1 + c t2), with
/// c, h the wall MID-LINE width and height.  Throws std::invalid_argument
/// unless all four are > 0.
inline double thin_walled_box_warping_beta(double c, double h, double t1, double t2) {
  if (!(c > 0.0) || !(h > 0.0) || !(t1 > 0.0) || !(t2 > 0.0)) {
    throw std::invalid_argument("thin_walled_box_warping_beta: c, h, t1, t2 must be > 0");
  }
  return (h * t1 - c * t2) / (h * t1 + c * t2);
}

/// Same, for a box given by its outer dimensions (section_geometry.hpp):
/// mid-line width c - t2, mid-line height h - t1.
inline double thin_walled_box_warping_beta(const BoxDimensions& box) {
  return thin_walled_box_warping_beta(box.midline_width(), box.midline_height(), box.t1, box.t2);
}

inline BilinearWarping thin_walled_box_warping(const BoxDimensions& box) {
  return {thin_walled_box_warping_beta(box)};
}

/// Ritz estimate of beta.  With phi~ = beta y0 z0 the Saint-Venant shear
/// strains per unit twist are gamma_xy = (beta - 1) z0, gamma_xz = (beta + 1) y0,
/// and the torsion energy per unit G and twist^2 is
///     J(beta) = (beta - 1)^2 Izz_xy + (beta + 1)^2 Iyy_xz,
/// Izz_xy = integral of z0^2 over the parts that carry tau_xy,
/// Iyy_xz = integral of y0^2 over the parts that carry tau_xz
/// (y0, z0 from the twist centre, here the elastic axis).  J is least for
///     beta = (Izz_xy - Iyy_xz)/(Izz_xy + Iyy_xz).
/// Solid section of one isotropic material: both integrals over the whole
/// section (exact for an ellipse).  Thin-walled box with the flange laws of
/// Eqs. 57-58 (tau_xz = 0 in horizontal, tau_xy = 0 in vertical flanges):
/// Izz_xy over the horizontal flanges, Iyy_xz over the vertical ones; this
/// tends to thin_walled_box_warping_beta as the walls get thin.  An
/// independent route to Eq. 63.
inline double ritz_bilinear_warping_beta(double Izz_xy, double Iyy_xz) {
  return (Izz_xy - Iyy_xz) / (Izz_xy + Iyy_xz);
}

/// Solid, uniform shear modulus: beta = (I6 - I4)/(I6 + I4).
inline double ritz_bilinear_warping_beta(const CrossSection& s) {
  return ritz_bilinear_warping_beta(moment(s, 0, 2), moment(s, 2, 0));
}

/// J(beta) of the formula above.
inline double bilinear_warping_torsion_constant(double Izz_xy, double Iyy_xz, double beta) {
  return (beta - 1.0) * (beta - 1.0) * Izz_xy + (beta + 1.0) * (beta + 1.0) * Iyy_xz;
}

}  // namespace imra::structure
