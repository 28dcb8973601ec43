#pragma once
// Peters–He finite-state inflow (Peters, Boyd & He 1989; Peters & He 1991, 1995) in the common form of
// aero/finite_state_inflow.hpp, nondimensional by Omega R, R and time psi = Omega t:
//
//   M a' + L^-1 a = tau,   lambda_i(r, psi) = sum_j a_j phi_j(r) t_j(psi),
//   tau_j = sum_q int_0^1 f_q(r) phi_j(r) t_j(psi_q) dr         (the drive w_j is the shape phi_j),
//
// one state per harmonic m = 0 .. max_harmonic, radial index n = m + 1, m + 3, ... with n - 1 <= max_power
// (the highest power of r in phi_n^m is r^(n-1)), cos for every m and sin for m >= 1. In Peters' own form
//   K alpha' + Vm Lhat^-1 alpha = tau_P / 2,  tau_P = (1/2 for m = 0, 1 for m > 0) * tau,
// (K = diag((2/pi) H_n^m), Lhat = the Gamma matrix with the wake skew, Vm the mass-flow matrix) so that
//   M = diag(K_j / s_j),  L^-1 = diag(1 / s_j) Vm Lhat^-1,  s_j = 1/4 (m = 0), 1/2 (m > 0).
// Signs as aero/dynamic_inflow.hpp: psi = 0 aft, counterclockwise from above, inflow positive down.
// doc/theory/peters-he-inflow.md.
#include <complex>
#include <vector>

#include <Eigen/Dense>

#include "aero/dynamic_inflow.hpp"
#include "aero/finite_state_inflow.hpp"

namespace imra::aero {

// One state of the model: harmonic m, radial index n (m + n odd), cos or sin.
struct PetersHeIndex {
  int harmonic = 0;  // m
  int radial = 1;    // n
  bool sine = false;
};

// H_n^m = (n+m-1)!! (n-m-1)!! / ((n+m)!! (n-m)!!), with (-1)!! = 0!! = 1; needs 0 <= m < n.
double peters_he_h(int m, int n);

// phi_n^m(r) = Pbar_n^m(nu) / nu, nu = sqrt(1 - r^2): coefficients of r^0 .. r^(n-1) (zero below r^m and
// in every other power): r^m times a Gauss hypergeometric polynomial in r^2, normalized so that
// int_0^1 phi_n^m phi_j^m nu r dr = delta_nj. Needs 0 <= m < n, m + n odd.
std::vector<double> peters_he_shape(int m, int n);

// Gamma_jn^rm of the skewed-wake gain (row: inflow state (r, j); column: pressure (m, n)), the closed forms
// of Peters & He (doc/theory/peters-he-inflow.md, (12)): r + m even, r + m odd with |n - j| = 1, else 0.
double peters_he_gamma(int r, int j, int m, int n);

// The states of a truncation in the model's order: all cos states (m ascending, n ascending), then all
// sin states (m >= 1, same order). Throws std::invalid_argument for max_harmonic < 0, max_power < 0,
// max_harmonic > max_power (harmonic m has no shape of power <= max_power), or max_power > 24.
std::vector<PetersHeIndex> peters_he_states(int max_harmonic, int max_power);

// Peters' gain matrix Lhat(chi) on the states (hover: the diagonal blocks m = r; X = tan(chi / 2)):
//   cos, r = 0:  X^m Gamma_jn^0m
//   cos, r > 0:  (X^|m - r| + (-1)^min(r, m) X^(m + r)) Gamma_jn^rm
//   sin:         (X^|m - r| - (-1)^min(r, m) X^(m + r)) Gamma_jn^rm,   no cos-sin coupling.
Eigen::MatrixXd peters_he_gain_shape(const std::vector<PetersHeIndex>& states, double chi);

// Which flow parameter multiplies the (0, 1) state's row of Vm: the perturbation model about a steady flow
// (V on every state, as pitt_peters(): d(V_T lambda_0) / d lambda_0 = V) or the steady nonlinear model's
// total flow V_T (Peters & He; V on the others).
enum class PetersHeFlow { perturbation, steady };

// The model at a flow through the disk. Throws std::invalid_argument for bad truncations (see
// peters_he_states) and when V_T or V is not > 0 (no flow through the disk).
FiniteStateInflow peters_he(const DiskFlow& flow, int max_harmonic, int max_power,
                            PetersHeFlow flow_parameter = PetersHeFlow::perturbation);

// The steady states of any finite-state model, L^-1 a = tau solved for a.
Eigen::VectorXd steady_inflow_states(const FiniteStateInflow& model, const Eigen::VectorXd& tau);

// The exponents of the free inflow, M a' + L^-1 a = 0: the eigenvalues of -M^-1 L^-1 per rev, sorted by
// real part, least damped first.
std::vector<std::complex<double>> free_inflow_exponents(const FiniteStateInflow& model);

}  // namespace imra::aero
