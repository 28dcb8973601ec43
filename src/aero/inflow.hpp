#pragma once
// Induced inflow of the rotor (nondimensional by Omega R):
//   uniform: momentum theory with Glauert's forward-flight formula,
//     lambda = mu tan(alpha) + C_T / (2 sqrt(mu^2 + lambda^2)),  lambda_i = lambda - mu tan(alpha)
//     (alpha: disk angle of attack, positive nose down for propulsive trim), solved by Newton;
//   linear: Drees' first-harmonic distribution
//     lambda_i(r, psi) = lambda_0 (1 + kx r cos psi + ky r sin psi),
//     kx = 4/3 (1 - cos chi - 1.8 mu^2) / sin chi,  ky = -2 mu,  chi = atan(mu / lambda) (wake skew).
// The solvers see the inflow through one object, Inflow: the free stream's part
// and the induced part of lambda(r, psi) that the aerodynamic operator evaluates
// at every chord point, and the momentum equation that the trim closes.
// (doc/theory/inflow.md)
#include <string>
#include <vector>

#include "model/rotor_model.hpp"

namespace imra::aero {

// Inflow through the disk, positive down, per Omega R:
//   lambda(r, psi) = lambda_free + lambda_induced (1 + kx r cos psi + ky r sin psi)
//                    + d0 + d1c r cos psi + d1s r sin psi
// (uniform when kx = ky = 0, Drees' linear distribution with drees_coefficients; d0, d1c, d1s:
// the dynamic-inflow states of aero/dynamic_inflow.hpp, zero without them).
struct Inflow {
  double lambda_free = 0.0;     // from the free stream through the disk (mu tan alpha_s)
  double lambda_induced = 0.0;  // mean induced inflow lambda_i
  double kx = 0.0, ky = 0.0;    // Drees' first-harmonic weights
  double d0 = 0.0, d1c = 0.0, d1s = 0.0;  // dynamic-inflow states (lambda_0, lambda_1c, lambda_1s perturbations)

  // lambda at radial position r (any scalar type: double, AD jets), psi given by its cosine and sine.
  template <typename T>
  T at(const T& r, const T& cos_psi, const T& sin_psi) const {
    const T base = T(lambda_free) + lambda_induced * (T(1.0) + kx * r * cos_psi + ky * r * sin_psi);
    if (d0 == 0.0 && d1c == 0.0 && d1s == 0.0) return base;  // the same bits as without the states
    return base + T(d0) + r * (d1c * cos_psi + d1s * sin_psi);
  }
  double total() const { return lambda_free + lambda_induced; }
  // Glauert's momentum equation for the mean induced inflow, as a residual:
  //   lambda_i - C_T / (2 sqrt(mu_x^2 + mu_y^2 + lambda^2)),  lambda = lambda_free + lambda_i.
  double momentum_residual(double thrust_coefficient, double mu_x, double mu_y) const {
    return glauert_residual(thrust_coefficient, mu_x, mu_y, total(), lambda_induced);
  }
  static double glauert_residual(double thrust_coefficient, double mu_x, double mu_y, double lambda, double lambda_i);
};

struct UniformInflow {
  double lambda = 0.0;    // total inflow ratio through the disk
  double lambda_i = 0.0;  // induced part
  int iterations = 0;
  bool converged = false;
  std::vector<double> residual_history;
};

// Throws std::invalid_argument for C_T <= 0 or mu < 0.
UniformInflow glauert_inflow(double thrust_coefficient, double advance_ratio, double disk_angle);

struct DreesCoefficients {
  double kx = 0.0, ky = 0.0, wake_skew = 0.0;  // wake skew angle chi, rad
};
DreesCoefficients drees_coefficients(double advance_ratio, double lambda);

// The blade-element thrust coefficient of the rotor at collective theta0 (rad), zero
// inflow, no flapping, the linear airfoil:
//   C_T0 = N_b / (2 pi) int_e^1 a c(x) x^2 (theta0 + twist(x)) dx
// (doc/theory/inflow.md): the momentum inflow of a prescribed-pitch hover needs C_T0 > 0.
double blade_element_thrust_at_zero_inflow(const model::RotorModel& rotor, double theta0);

// lambda_i at (r / R, psi) for the linear inflow (Inflow::at without the free stream's part).
double drees_inflow(const DreesCoefficients& k, double lambda_i0, double r, double psi);

}  // namespace imra::aero
