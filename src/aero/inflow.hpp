#pragma once
// Induced inflow of the rotor (nondimensional by Omega R):
//   uniform: momentum theory with Glauert's forward-flight formula,
//     lambda = mu tan(alpha) + C_T / (2 sqrt(mu^2 + lambda^2)),  lambda_i = lambda - mu tan(alpha)
//     (alpha: disk angle of attack, positive nose down for propulsive trim), solved by Newton;
//   linear: Drees' first-harmonic distribution
//     lambda_i(r, psi) = lambda_0 (1 + kx r cos psi + ky r sin psi),
//     kx = 4/3 (1 - cos chi - 1.8 mu^2) / sin chi,  ky = -2 mu,  chi = atan(mu / lambda) (wake skew).
// (doc/theory/inflow.md)
#include <string>
#include <vector>

#include "model/rotor_model.hpp"

namespace imra::aero {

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

// lambda_i at (r / R, psi) for the linear inflow.
double drees_inflow(const DreesCoefficients& k, double lambda_i0, double r, double psi);

}  // namespace imra::aero
