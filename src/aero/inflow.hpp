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
#include <algorithm>
#include <string>
#include <vector>

#include "aero/finite_state_inflow.hpp"
#include "model/rotor_model.hpp"

namespace imra::aero {

// Inflow through the disk, positive down, per Omega R:
//   lambda(r, psi) = lambda_free + lambda_induced (1 + kx r cos psi + ky r sin psi)
//                    + sum_j a_j phi_j(r) t_j(psi)
// (uniform when kx = ky = 0, Drees' linear distribution with drees_coefficients; a_j: the states of a
// finite-state inflow model, Pitt–Peters or Peters–He, with their shapes, aero/finite_state_inflow.hpp;
// none without them).
struct Inflow {
  double lambda_free = 0.0;     // from the free stream through the disk (mu tan alpha_s)
  double lambda_induced = 0.0;  // mean induced inflow lambda_i
  double kx = 0.0, ky = 0.0;    // Drees' first-harmonic weights
  // The finite-state inflow's distribution sum_j a_j phi_j(r) t_j(psi) collected by harmonic,
  // sum_m (C_m(r) cos m psi + S_m(r) sin m psi), C_m and S_m polynomials in r (coefficients of r^k);
  // empty: no states, or all at rest (set_state_inflow).
  std::vector<std::vector<double>> state_cos, state_sin;

  // lambda at radial position r (any scalar type: double, AD jets), psi given by its cosine and sine.
  template <typename T>
  T at(const T& r, const T& cos_psi, const T& sin_psi) const {
    const T base = T(lambda_free) + lambda_induced * (T(1.0) + kx * r * cos_psi + ky * r * sin_psi);
    if (state_cos.empty()) return base;  // the same bits as without the states
    return base + state_inflow(r, cos_psi, sin_psi);
  }
  // sum_m (C_m(r) cos m psi + S_m(r) sin m psi), cos(m psi) and sin(m psi) from cos psi and sin psi by
  // the recurrences c_(m+1) = 2 c c_m - c_(m-1), s_(m+1) = 2 c s_m - s_(m-1).
  template <typename T>
  T state_inflow(const T& r, const T& cos_psi, const T& sin_psi) const {
    T sum = evaluate_polynomial(state_cos[0], r);
    T c0 = T(1.0), s0 = T(0.0), c1 = cos_psi, s1 = sin_psi;
    for (std::size_t m = 1; m < state_cos.size(); ++m) {
      sum = sum + evaluate_polynomial(state_cos[m], r) * c1 + evaluate_polynomial(state_sin[m], r) * s1;
      const T c2 = 2.0 * cos_psi * c1 - c0, s2 = 2.0 * cos_psi * s1 - s0;
      c0 = c1, s0 = s1, c1 = c2, s1 = s2;
    }
    return sum;
  }
  // The distribution of the states a (one per shape): C_m = sum over the cosine states of harmonic m of
  // a_j phi_j, S_m likewise; all a zero: none (the same bits as without the states).
  void set_state_inflow(const std::vector<InflowStateShape>& shapes, const double* a) {
    state_cos.clear(), state_sin.clear();
    bool any = false;
    for (std::size_t j = 0; j < shapes.size(); ++j) any = any || a[j] != 0.0;
    if (!any) return;
    std::size_t top = 0;
    for (const InflowStateShape& s : shapes) top = std::max(top, static_cast<std::size_t>(s.harmonic));
    state_cos.assign(top + 1, {}), state_sin.assign(top + 1, {});
    for (std::size_t j = 0; j < shapes.size(); ++j) {
      std::vector<double>& p = (shapes[j].sine ? state_sin : state_cos)[static_cast<std::size_t>(shapes[j].harmonic)];
      if (p.size() < shapes[j].shape.size()) p.resize(shapes[j].shape.size(), 0.0);
      for (std::size_t k = 0; k < shapes[j].shape.size(); ++k) p[k] += a[j] * shapes[j].shape[k];
    }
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
