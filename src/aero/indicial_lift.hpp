#pragma once
// Attached-flow unsteady lift of a thin airfoil in state-space form (doc/theory/unsteady-airfoil.md):
// the circulatory lift follows the angle of attack at the three-quarter chord, alpha_34, through
// Wagner's indicial function, here Jones' two-term exponential approximation (R. T. Jones, NACA
// Report 681, 1940)
//   phi(s) = 1 - A1 exp(-b1 s) - A2 exp(-b2 s),   A1 = 0.165, b1 = 0.0455, A2 = 0.335, b2 = 0.3,
// s = (1/b) int U dt the distance travelled in semichords b. Duhamel's integral of phi is realised
// by two lag states,
//   dx_i/dt = (U / b) beta^2 b_i (A_i alpha_34 - x_i),   alpha_e = (1 - A1 - A2) alpha_34 + x1 + x2,
// and the circulatory lift is that of the quasi-steady theory at the effective angle alpha_e
// (beta^2 = 1 - M^2 scales the time constants: Leishman's compressible form, Prandtl-Glauert).
// In steady flow x_i = A_i alpha_34 and alpha_e = alpha_34: the quasi-steady (Greenberg) loads; in
// harmonic motion alpha_e / alpha_34 = C_J(k), Jones' approximation of Theodorsen's C(k).
// The scalar T is double or an AD type (ceres::Jet, ad::Gradient).
#include <array>
#include <cmath>
#include <complex>

namespace imra::aero {

struct IndicialCoefficients {
  double A1 = 0.165, b1 = 0.0455, A2 = 0.335, b2 = 0.3;  // Jones (1940)
};

inline constexpr int kAttachedFlowStates = 2;

// dx/dt of the two lag states (per unit time) for the angle alpha_34 and the speed ratio U / b.
template <typename T>
std::array<T, 2> attached_flow_rates(const IndicialCoefficients& c, const T& alpha34, const T& u_over_b,
                                     double beta2, const std::array<T, 2>& x) {
  return {u_over_b * (beta2 * c.b1) * (c.A1 * alpha34 - x[0]), u_over_b * (beta2 * c.b2) * (c.A2 * alpha34 - x[1])};
}

// alpha_e = (1 - A1 - A2) alpha_34 + x1 + x2.
template <typename T>
T effective_angle_of_attack(const IndicialCoefficients& c, const T& alpha34, const std::array<T, 2>& x) {
  return (1.0 - c.A1 - c.A2) * alpha34 + x[0] + x[1];
}

// The steady states for a constant alpha_34 (x_i = A_i alpha_34): where a periodic or trim solution starts.
template <typename T>
std::array<T, 2> steady_attached_flow_states(const IndicialCoefficients& c, const T& alpha34) {
  return {c.A1 * alpha34, c.A2 * alpha34};
}

// The state-space model's frequency response alpha_e / alpha_34 at reduced frequency k = omega b / U:
// C_J(k) = 1 - sum_i A_i i k / (beta^2 b_i + i k).
inline std::complex<double> jones_lift_deficiency(const IndicialCoefficients& c, double k, double beta2 = 1.0) {
  const std::complex<double> ik(0.0, k);
  return 1.0 - c.A1 * ik / (beta2 * c.b1 + ik) - c.A2 * ik / (beta2 * c.b2 + ik);
}

// Theodorsen's lift deficiency function C(k) = H1(k) / (H1(k) + i H0(k)), H_n = J_n - i Y_n the
// Hankel functions of the second kind (Theodorsen, NACA Report 496, 1935); k > 0.
inline std::complex<double> theodorsen_function(double k) {
  const std::complex<double> H0(std::cyl_bessel_j(0.0, k), -std::cyl_neumann(0.0, k));
  const std::complex<double> H1(std::cyl_bessel_j(1.0, k), -std::cyl_neumann(1.0, k));
  return H1 / (H1 + std::complex<double>(0.0, 1.0) * H0);
}

}  // namespace imra::aero
