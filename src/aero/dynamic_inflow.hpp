#pragma once
// Pitt–Peters dynamic inflow (Pitt & Peters 1981; the wake-skew L matrix of Peters & HaQuang
// 1988), in the fixed (shaft) frame, nondimensional by Omega R and time psi = Omega t:
//
//   M lambda' + L^-1 lambda = C,   lambda = (lambda_0, lambda_1c, lambda_1s),  C = (C_T, C_c, C_s),
//
// the induced inflow lambda_0 + lambda_1c r cos psi + lambda_1s r sin psi driven by the rotor's
// aerodynamic thrust C_T and the first moments of its thrust
//   C_c = sum_blades int r dT cos psi_k / (rho pi R^3 (Omega R)^2)  (= -M_Y of the shaft frame: more thrust aft)
//   C_s = sum_blades int r dT sin psi_k / (rho pi R^3 (Omega R)^2)  (=  M_X of the shaft frame: more thrust on the advancing side)
// (Peters' C_L, C_M are the aircraft roll and pitch moments, C_L = -C_s, C_M = -C_c; with these signs
// M is positive and L = Lbar / V with
//   M = diag(8 / (3 pi), 16 / (45 pi), 16 / (45 pi)),
//   Lbar = [ 1/2                 -15 pi/64 tan(chi/2)        0                 ]
//          [ 15 pi/64 tan(chi/2)  4 cos chi / (1 + cos chi)  0                 ]
//          [ 0                    0                          4 / (1 + cos chi) ],
// chi = atan(mu / lambda) the wake skew, V = (mu^2 + lambda (lambda + lambda_i)) / sqrt(mu^2 + lambda^2)
// the mass-flow parameter of a perturbation, V_T = sqrt(mu^2 + lambda^2) the total flow of the steady
// thrust row. (doc/theory/dynamic-inflow.md)
#include <Eigen/Dense>
#include <complex>
#include <string>
#include <vector>

#include "aero/finite_state_inflow.hpp"

namespace imra::aero {

// The flow through the disk: in-plane advance ratio mu, total inflow lambda (positive down, free
// stream's part included) and its induced part lambda_i.
struct DiskFlow {
  double mu = 0.0, lambda = 0.0, lambda_i = 0.0;
};

double wake_skew(const DiskFlow& f);        // chi = atan2(mu, lambda), rad
double total_flow(const DiskFlow& f);       // V_T = sqrt(mu^2 + lambda^2)
double mass_flow(const DiskFlow& f);        // V = (mu^2 + lambda (lambda + lambda_i)) / V_T

Eigen::Matrix3d pitt_peters_apparent_mass();        // M
Eigen::Matrix3d pitt_peters_gain_shape(double chi);  // Lbar(chi): L = Lbar / V

// The perturbation model about a steady flow: M, L = Lbar / V, L^-1 and the time constants.
struct PittPeters {
  DiskFlow flow;
  double chi = 0.0, VT = 0.0, V = 0.0;
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero(), L = Eigen::Matrix3d::Zero(), L_inverse = Eigen::Matrix3d::Zero();
  // The exponents of the free inflow, M w' + L^-1 w = 0: the eigenvalues of -(L M)^-1, per rev (time
  // psi), sorted by real part, least damped first. Their time constants -1 / Re: in hover
  // tau_0 = 4 / (3 pi V) and tau_c = tau_s = 32 / (45 pi V); in forward flight the lambda_0 - lambda_1c pair
  // may be complex (L is not symmetric in these signs).
  std::vector<std::complex<double>> exponents() const;
};
// Throws std::invalid_argument when V <= 0 (no flow through the disk: no momentum inflow).
PittPeters pitt_peters(const DiskFlow& f);

// The steady nonlinear model: diag(V_T, V, V) Lbar(chi)^-1 lambda = C with lambda the induced
// states and the flow from mu, the free stream's inflow mu_z and lambda_0 itself (lambda = mu_z + lambda_0):
//   lambda = Lbar(chi) diag(1 / V_T, 1 / V, 1 / V) C,
// solved for lambda_0 by Newton's method with numerical slope (the other two states follow).
// With C = (C_T, 0, 0) in hover: lambda_0 = sqrt(C_T / 2); with C_c = 0 in forward flight the
// thrust row is Glauert's equation. Throws std::runtime_error if it does not converge.
struct SteadyInflow {
  Eigen::Vector3d lambda = Eigen::Vector3d::Zero();
  int iterations = 0;
  double residual = 0.0;
};
SteadyInflow steady_pitt_peters(double mu, double mu_z, const Eigen::Vector3d& loads);

// The steady model at a given mean induced inflow lambda_0, for the trim (DYNINF BASE PITT;
// doc/theory/dynamic-inflow.md, "The steady inflow as the trim's inflow"). With the flow from mu,
// mu_z and lambda_0 (lambda = mu_z + lambda_0) and k = 15 pi / 64 tan(chi / 2), the thrust row of
// lambda = Lbar diag(1 / V_T, 1 / V, 1 / V) C as a residual in lambda_0,
//   r_T = lambda_0 - (C_T / (2 V_T) - k C_c / V)        (Glauert's equation when C_c = 0),
// and, where it holds (C_T / V_T = 2 (lambda_0 + k C_c / V)), the first harmonics from lambda_0 and
// the first moments alone,
//   lambda_1c = 2 k (lambda_0 + k C_c / V) + 4 cos chi / (1 + cos chi) C_c / V,
//   lambda_1s = 4 / (1 + cos chi) C_s / V.
// Both throw std::invalid_argument when V_T or V is not > 0 (no flow through the disk).
double steady_pitt_peters_thrust_residual(double mu, double mu_z, double lambda_0, double C_T, double C_c);
Eigen::Vector2d steady_pitt_peters_harmonics(double mu, double mu_z, double lambda_0, double C_c, double C_s);

// Pitt–Peters as a finite-state model (aero/finite_state_inflow.hpp): the states
// (lambda_0, lambda_1c, lambda_1s) = INFL0, INFL1C, INFL1S with shapes and drives (1, r, r) and the
// model's M and L^-1.
FiniteStateInflow pitt_peters_states(const PittPeters& p);
std::vector<std::string> pitt_peters_labels();  // INFL0, INFL1C, INFL1S

// The inflow states of the blade equations (solve/blade_equations.hpp, the extra-state block):
// perturbations a of a finite-state model (Pitt–Peters, Peters–He) about the trim's inflow, with
//   M a' + L^-1 a = tau(psi) - tau_ref,
// tau closed from the one blade's aerodynamic thrust per unit span f(r) at its azimuth psi (per
// rho pi R^2 (Omega R)^2 per unit of r):
//   tau_j = k_j int_0^1 f(r) w_j(r) t_j(psi) dr,  k_j = k_T for m_j = 0, k_M for m_j > 0
// (doc/theory/dynamic-inflow.md, "Closing the single-blade problem").
struct InflowStateEquations {
  FiniteStateInflow model;                     // states, M, L^-1 (no states: not set)
  Eigen::VectorXd reference;                   // tau_ref: the closure's mean drive over the response
  double thrust_weight = 0.0, moment_weight = 0.0;  // k_T, k_M
  // The interblade phase group p the closure is for, with the rotor's N blades: a state of harmonic m is
  // driven only when m = +-p (mod N) (the blades' loads of group p sum to nothing in the other harmonics;
  // doc/theory/dynamic-inflow.md, "Closing the single-blade problem"); p < 0: every harmonic (the
  // coincident blades, and the rotor's own closure of solve/rotor_inflow_stability.hpp).
  int group = -1, blades = 0;
  // k_j of a state of harmonic m: with a group, zero outside it and inside k_T for the collective group
  // (m = 0, N, 2N, ...), k_M for the others; without one, k_T for m = 0 and k_M for m > 0.
  // (A one-bladed rotor has one group: every harmonic, as without one.)
  double harmonic_weight(int m) const {
    if (group >= 0 && blades > 1) {
      const int r = m % blades, p = group % blades;
      if (r != p && r != (blades - p) % blades) return 0.0;
      return p == 0 ? thrust_weight : moment_weight;
    }
    return m == 0 ? thrust_weight : moment_weight;
  }
  bool set() const { return model.size() > 0; }
  int size() const { return model.size(); }
  Eigen::VectorXd drive_reference() const {  // tau_ref (none given: zero)
    return reference.size() ? reference : Eigen::VectorXd::Zero(size());
  }
};

}  // namespace imra::aero
