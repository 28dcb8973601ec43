// stress_strain_law.hpp -- the section material law at a point (Celi 1992
// Eq. 19 restricted to the Bernoulli-Euler stresses sigma_xx, tau_xy, tau_xz).
//
// STRAIN CONVENTION: the shear strains passed to every law are ENGINEERING
// shear strains, gamma_xy = G_x . G_y = 2 eps_xy and gamma_xz = G_x . G_z =
// 2 eps_xz, where eps_xy = (1/2) G_x . G_y is the tensor component of Eq. 16.
// With that reading the paper's constitutive equations are all right as
// printed: Eq. 56 tau = G gamma, Eqs. 57-58 (CLT Qbar multiply engineering
// shear strain), Eqs. 54-55 (Hahn & Tsai's nonlinear shear law is written in
// engineering shear strain).  from_tensor_strains() does the doubling for a
// caller holding Eq. 16 tensor components.
//
// A law is any type L with  template <class T> SectionStress<T> operator()(const SectionStrain<T>&) const;
// (concept StressStrainLawFor).  StressStrainLaw is the closed set used by the
// section tables; evaluate() dispatches on it for any scalar type T.
// Theory: doc/theory/structure-composite-lamina.md, structure-shear-law.md.
#pragma once

#include <algorithm>
#include <concepts>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "structure/composite_lamina.hpp"
#include "ad/scalar_part.hpp"

namespace imra::structure {

template <typename T>
struct SectionStrain {
  T eps_xx{0.0};    ///< axial strain
  T gamma_xy{0.0};  ///< engineering shear strain, = 2 eps_xy of Eq. 16
  T gamma_xz{0.0};  ///< engineering shear strain, = 2 eps_xz of Eq. 16
};

template <typename T>
SectionStrain<T> from_tensor_strains(const T& eps_xx, const T& eps_xy, const T& eps_xz) {
  return {eps_xx, 2.0 * eps_xy, 2.0 * eps_xz};
}

template <typename T>
struct SectionStress {
  T sigma_xx{0.0};
  T tau_xy{0.0};
  T tau_xz{0.0};
};

template <typename L, typename T>
concept StressStrainLawFor = requires(const L& law, const SectionStrain<T>& e) {
  { law(e) } -> std::same_as<SectionStress<T>>;
};

/// Eq. 56: sigma_xx = E eps_xx, tau_xy = G gamma_xy, tau_xz = G gamma_xz.
struct IsotropicLinearLaw {
  double E = 0.0;
  double G = 0.0;
  template <typename T>
  SectionStress<T> operator()(const SectionStrain<T>& e) const {
    return {E * e.eps_xx, G * e.gamma_xy, G * e.gamma_xz};
  }
};

/// Eq. 57, lamina of a horizontal flange (wall in the x-y plane):
///   sigma_xx = A11 eps_xx + A16 gamma_xy,  tau_xy = A16 eps_xx + A66 gamma_xy,  tau_xz = 0.
/// (The printed third line "tau_yx = 0" means tau_xz = 0.)
struct HorizontalFlangeLaw {
  FlangeStiffness<double> A{};
  template <typename T>
  SectionStress<T> operator()(const SectionStrain<T>& e) const {
    return {A.A11 * e.eps_xx + A.A16 * e.gamma_xy, A.A16 * e.eps_xx + A.A66 * e.gamma_xy, T(0.0)};
  }
};

/// Eq. 58, lamina of a vertical flange (wall in the x-z plane):
///   sigma_xx = A11 eps_xx + A16 gamma_xz,  tau_xy = 0,  tau_xz = A16 eps_xx + A66 gamma_xz.
/// (The printed first line couples eps_xy; in a vertical wall it must be eps_xz.)
struct VerticalFlangeLaw {
  FlangeStiffness<double> A{};
  template <typename T>
  SectionStress<T> operator()(const SectionStrain<T>& e) const {
    return {A.A11 * e.eps_xx + A.A16 * e.gamma_xz, T(0.0), A.A16 * e.eps_xx + A.A66 * e.gamma_xz};
  }
};

/// Flange laws of a lamina of ply angle Lambda (rad), Eqs. 57-58 with the
/// paper's zero-transverse-strain reduction unless told otherwise.
HorizontalFlangeLaw horizontal_flange_law(const LaminaProperties& p, double ply_angle,
                                          FlangeAssumption a = FlangeAssumption::zero_transverse_strain);
VerticalFlangeLaw vertical_flange_law(const LaminaProperties& p, double ply_angle,
                                      FlangeAssumption a = FlangeAssumption::zero_transverse_strain);

/// tau(gamma) given by a table of (gamma_i, tau_i), 0 <= gamma_0 < gamma_1 < ...,
/// applied by linear interpolation.  Policies (structure-shear-law.md):
///  * the origin is an implicit node: if gamma_0 > 0 the law is linear between
///    (0, 0) and the first pair; a first pair (0, tau_0) needs tau_0 = 0;
///  * odd-symmetric extension: tau(-gamma) = -tau(gamma);
///  * past the last pair: linear extrapolation with the slope of the last segment;
///  * Jet arguments: the segment is chosen from the scalar part of |gamma|, so
///    the derivative is that segment's slope (at a node: the slope of the
///    segment on the side away from zero).
class TabulatedShearLaw {
 public:
  /// Throws std::invalid_argument on fewer than one pair, non-increasing or
  /// negative strains, a nonzero stress at zero strain, or mismatched sizes.
  /// All stresses are multiplied by stress_scale (e.g. psi -> Pa).
  TabulatedShearLaw(std::vector<double> strain, std::vector<double> stress, double stress_scale = 1.0);
  explicit TabulatedShearLaw(const std::vector<std::pair<double, double>>& table, double stress_scale = 1.0);

  template <typename T>
  T operator()(const T& gamma) const {
    const double g = ad::scalar_part(gamma);
    if (g < 0.0) return -evaluate_positive(-gamma, -g);
    return evaluate_positive(gamma, g);
  }

  /// d tau / d gamma used by operator(): the slope of the selected segment.
  double slope(double gamma) const;

  const std::vector<double>& strains() const { return strain_; }
  const std::vector<double>& stresses() const { return stress_; }

 private:
  /// Index i of the segment [strain_[i], strain_[i+1]] used for g >= 0.
  std::size_t segment(double g) const;
  template <typename T>
  T evaluate_positive(const T& gamma, double g) const {
    const std::size_t i = segment(g);
    return stress_[i] + slope_[i] * (gamma - strain_[i]);
  }

  std::vector<double> strain_;  // with the origin prepended
  std::vector<double> stress_;
  std::vector<double> slope_;   // slope_[i] of segment i
};

/// Celi 1992 Example II material: sigma_xx = E eps_xx and both shear stresses
/// from the same tabulated tau(gamma) (Eqs. 54-55 in table look-up form).
struct TabulatedShearMaterialLaw {
  double E = 0.0;
  TabulatedShearLaw shear;
  template <typename T>
  SectionStress<T> operator()(const SectionStrain<T>& e) const {
    return {E * e.eps_xx, shear(e.gamma_xy), shear(e.gamma_xz)};
  }
};

using StressStrainLaw =
    std::variant<IsotropicLinearLaw, HorizontalFlangeLaw, VerticalFlangeLaw, TabulatedShearMaterialLaw>;

template <typename T>
SectionStress<T> evaluate(const StressStrainLaw& law, const SectionStrain<T>& e) {
  return std::visit([&](const auto& l) { return l(e); }, law);
}

}  // namespace imra::structure
