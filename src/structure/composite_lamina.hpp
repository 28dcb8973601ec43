// composite_lamina.hpp -- classical lamination theory for one lamina and the
// reduced one-dimensional flange laws of Celi 1992 Eqs. 57-58.
//
// Lamina axes: 1 along the fibres, 2 transverse in the lamina plane.
// Laminate (wall) axes: x along the beam axis, s in the wall plane across the
// span: s = y (chordwise, toward the leading edge) for the horizontal flanges,
// s = z (up, toward the top flange) for the vertical flanges.
// Ply angle Lambda: the fibre direction 1 is rotated from x toward s by Lambda,
// so a positive Lambda in a vertical flange puts the fibres toward the top
// flange (the paper's sign).  All shear strains are ENGINEERING shear strains
// gamma = 2 eps_tensor, and
//     {sigma_x, sigma_s, tau_xs} = [Qbar] {eps_x, eps_s, gamma_xs}.
// Derivation and numbers: doc/theory/structure-composite-lamina.md
// (Jones, "Mechanics of Composite Materials", Ch. 2).
#pragma once

#include <cmath>

namespace imra::structure {

/// Engineering constants of an orthotropic lamina in plane stress.
struct LaminaProperties {
  double E1 = 0.0;    ///< fibre-direction Young's modulus
  double E2 = 0.0;    ///< transverse Young's modulus
  double G12 = 0.0;   ///< in-plane shear modulus
  double nu12 = 0.0;  ///< major Poisson ratio (strain in 2 from stress in 1)
  double nu21() const { return nu12 * E2 / E1; }
};

/// Throws std::invalid_argument unless E1, E2, G12 > 0 and nu12^2 < E1/E2
/// (positive-definite compliance).
void validate(const LaminaProperties& p);

/// T300/5208 graphite/epoxy, Tsai & Hahn, "Introduction to Composite
/// Materials", Technomic 1980, table of typical unidirectional properties (E1 = 181 GPa, E2 = 10.3 GPa,
/// G12 = 7.17 GPa, nu12 = 0.28), in pascals.
LaminaProperties t300_5208();

/// Reduced (plane-stress) stiffnesses in the lamina axes.
template <typename T = double>
struct ReducedStiffness {
  T Q11, Q12, Q22, Q66;
};

/// Q11 = E1/(1 - nu12 nu21), Q12 = nu12 E2/(1 - nu12 nu21), Q22 = E2/(1 - nu12 nu21), Q66 = G12.
inline ReducedStiffness<double> reduced_stiffness(const LaminaProperties& p) {
  validate(p);
  const double d = 1.0 - p.nu12 * p.nu21();
  return {p.E1 / d, p.nu12 * p.E2 / d, p.E2 / d, p.G12};
}

/// Transformed reduced stiffnesses in the wall axes (x, s).
template <typename T = double>
struct TransformedReducedStiffness {
  T Q11, Q12, Q16, Q22, Q26, Q66;
};

/// Qbar(Lambda), m = cos Lambda, n = sin Lambda (Jones, Ch. 2):
///   Qbar11 = Q11 m^4 + 2(Q12 + 2Q66) m^2 n^2 + Q22 n^4
///   Qbar12 = (Q11 + Q22 - 4Q66) m^2 n^2 + Q12 (m^4 + n^4)
///   Qbar22 = Q11 n^4 + 2(Q12 + 2Q66) m^2 n^2 + Q22 m^4
///   Qbar16 = (Q11 - Q12 - 2Q66) m^3 n + (Q12 - Q22 + 2Q66) m n^3
///   Qbar26 = (Q11 - Q12 - 2Q66) m n^3 + (Q12 - Q22 + 2Q66) m^3 n
///   Qbar66 = (Q11 + Q22 - 2Q12 - 2Q66) m^2 n^2 + Q66 (m^4 + n^4)
/// T may be a ceres::Jet (derivatives with respect to the ply angle).
template <typename T>
TransformedReducedStiffness<T> transformed_reduced_stiffness(const ReducedStiffness<double>& Q,
                                                             const T& ply_angle) {
  using std::cos;
  using std::sin;
  const T m = cos(ply_angle), n = sin(ply_angle);
  const T m2 = m * m, n2 = n * n, m4 = m2 * m2, n4 = n2 * n2, mn2 = m2 * n2;
  const T m3n = m2 * m * n, mn3 = m * n2 * n;
  TransformedReducedStiffness<T> B;
  B.Q11 = Q.Q11 * m4 + 2.0 * (Q.Q12 + 2.0 * Q.Q66) * mn2 + Q.Q22 * n4;
  B.Q12 = (Q.Q11 + Q.Q22 - 4.0 * Q.Q66) * mn2 + Q.Q12 * (m4 + n4);
  B.Q22 = Q.Q11 * n4 + 2.0 * (Q.Q12 + 2.0 * Q.Q66) * mn2 + Q.Q22 * m4;
  B.Q16 = (Q.Q11 - Q.Q12 - 2.0 * Q.Q66) * m3n + (Q.Q12 - Q.Q22 + 2.0 * Q.Q66) * mn3;
  B.Q26 = (Q.Q11 - Q.Q12 - 2.0 * Q.Q66) * mn3 + (Q.Q12 - Q.Q22 + 2.0 * Q.Q66) * m3n;
  B.Q66 = (Q.Q11 + Q.Q22 - 2.0 * Q.Q12 - 2.0 * Q.Q66) * mn2 + Q.Q66 * (m4 + n4);
  return B;
}

/// Tsai-Pagano invariants (Jones, Ch. 2; Tsai & Pagano 1968).
struct LaminaInvariants {
  double U1, U2, U3, U4, U5;
};

/// U1 = (3Q11 + 3Q22 + 2Q12 + 4Q66)/8, U2 = (Q11 - Q22)/2,
/// U3 = (Q11 + Q22 - 2Q12 - 4Q66)/8, U4 = (Q11 + Q22 + 6Q12 - 4Q66)/8,
/// U5 = (Q11 + Q22 - 2Q12 + 4Q66)/8.
inline LaminaInvariants tsai_pagano_invariants(const ReducedStiffness<double>& Q) {
  return {(3.0 * Q.Q11 + 3.0 * Q.Q22 + 2.0 * Q.Q12 + 4.0 * Q.Q66) / 8.0, (Q.Q11 - Q.Q22) / 2.0,
          (Q.Q11 + Q.Q22 - 2.0 * Q.Q12 - 4.0 * Q.Q66) / 8.0, (Q.Q11 + Q.Q22 + 6.0 * Q.Q12 - 4.0 * Q.Q66) / 8.0,
          (Q.Q11 + Q.Q22 - 2.0 * Q.Q12 + 4.0 * Q.Q66) / 8.0};
}

/// Qbar from the invariants (multiple-angle form):
///   Qbar11 = U1 + U2 cos2L + U3 cos4L,  Qbar22 = U1 - U2 cos2L + U3 cos4L,
///   Qbar12 = U4 - U3 cos4L,             Qbar66 = U5 - U3 cos4L,
///   Qbar16 = U2/2 sin2L + U3 sin4L,     Qbar26 = U2/2 sin2L - U3 sin4L.
template <typename T>
TransformedReducedStiffness<T> transformed_from_invariants(const LaminaInvariants& U, const T& ply_angle) {
  using std::cos;
  using std::sin;
  const T c2 = cos(2.0 * ply_angle), c4 = cos(4.0 * ply_angle);
  const T s2 = sin(2.0 * ply_angle), s4 = sin(4.0 * ply_angle);
  return {U.U1 + U.U2 * c2 + U.U3 * c4, U.U4 - U.U3 * c4, 0.5 * U.U2 * s2 + U.U3 * s4,
          U.U1 - U.U2 * c2 + U.U3 * c4, 0.5 * U.U2 * s2 - U.U3 * s4, U.U5 - U.U3 * c4};
}

/// Coefficients of a one-dimensional flange law
///   sigma_xx = A11 eps_xx + A16 gamma_xs,   tau_xs = A16 eps_xx + A66 gamma_xs.
template <typename T = double>
struct FlangeStiffness {
  T A11, A16, A66;
};

/// How the in-plane transverse direction s of a wall is treated.
enum class FlangeAssumption {
  /// eps_ss = 0: A = (Qbar11, Qbar16, Qbar66) -- what Celi 1992 Eqs. 57-58 and
  /// Panda & Chopra (Vertica 1987) use.
  zero_transverse_strain,
  /// sigma_ss = 0 (eps_ss condensed out): A11 = Qbar11 - Qbar12^2/Qbar22,
  /// A16 = Qbar16 - Qbar12 Qbar26/Qbar22, A66 = Qbar66 - Qbar26^2/Qbar22.
  zero_transverse_stress
};

template <typename T>
FlangeStiffness<T> flange_stiffness(const TransformedReducedStiffness<T>& B,
                                    FlangeAssumption a = FlangeAssumption::zero_transverse_strain) {
  if (a == FlangeAssumption::zero_transverse_strain) return {B.Q11, B.Q16, B.Q66};
  return {B.Q11 - B.Q12 * B.Q12 / B.Q22, B.Q16 - B.Q12 * B.Q26 / B.Q22, B.Q66 - B.Q26 * B.Q26 / B.Q22};
}

}  // namespace imra::structure
