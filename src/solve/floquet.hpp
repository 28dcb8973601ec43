#pragma once
// Floquet stability of a linear periodic system x' = A(psi) x with period T
// (2 pi: one rotor revolution in psi = Omega t):
//   the transition matrix Phi(T) (Phi' = A Phi, Phi(0) = I) by the transition-matrix
//   integrator (solve/transition_matrix.hpp) at tight tolerances;
//   its eigenvalues Lambda_k (characteristic multipliers) and the characteristic
//   exponents eta_k = ln(Lambda_k) / T, per rev: Re = damping, Im = frequency
//   modulo 1/rev (T = 2 pi), the integer ambiguity resolved by an estimate.
// (doc/theory/floquet.md)
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "solve/solver_error.hpp"
#include "solve/transition_matrix.hpp"

namespace imra::solve {

struct TransitionOptions {
  double period = 6.283185307179586;
  double relative_tolerance = 1e-11;
  double absolute_tolerance = 1e-13;
  long max_steps = 200000;
  int threads = 2;  // columns integrated concurrently
  bool magnus = false;  // the Magnus integrator (serial, step doubling) instead of CVODE Adams
  // > 0: Phi also at psi_k = k T / samples, k = 0 .. samples - 1 (CVODE's dense output between its own
  // steps: Phi(T) is unchanged), for the harmonic content of the Floquet modes (solve/floquet_modes.hpp).
  int samples = 0;
};

struct TransitionMatrix {
  Eigen::MatrixXd phi;  // Phi(T)
  long steps = 0;       // CVODE steps, all columns
  std::vector<Eigen::MatrixXd> samples;  // Phi(k T / samples), k = 0 .. samples - 1 (options.samples > 0)
};

// Throws SolverError (with CVODE's message and the column) if CVODE fails.
TransitionMatrix transition_matrix(const PeriodicMatrix& A, int n, const TransitionOptions& options = {});

struct CharacteristicExponent {
  std::complex<double> multiplier;  // Lambda
  std::complex<double> exponent;    // eta = ln(Lambda) / T; Im in (-1/(2T/2pi), ...] before resolution
  Eigen::VectorXcd eigenvector;
  // A constant system's exponent (an eigenvalue s of A, solve/constant_coefficient.hpp): Im s, the
  // frequency without the integer ambiguity of ln (unset for exponents of a transition matrix).
  std::optional<double> exact_frequency;
};

// Decreasing real part of the exponent (least stable first), then decreasing imaginary part.
void sort_least_stable_first(std::vector<CharacteristicExponent>& exponents);

// Sorted by decreasing real part of the exponent (least stable first).
std::vector<CharacteristicExponent> characteristic_exponents(const Eigen::MatrixXd& phi, double period = 6.283185307179586);

// The frequency Im(eta) + k 2pi/T (integer k) closest to an estimate (e.g. a
// rotating natural frequency of the mode): removes the integer ambiguity of ln.
double resolve_frequency(double imaginary_part, double estimate, double period = 6.283185307179586);

// For a state x = (y, ydot) in n modal coordinates (the basis [Phi] of Eq. 46):
// the mode each exponent belongs to, by its eigenvector's modal participation
// p_j = (|x_j|^2 + |x_{n+j}|^2 / |eta|^2) / sum, and its frequency resolved
// against that mode's rotating frequency.
// Modal participation of an eigenvector x = (y, ydot, w) over n modes and the `extra` first-order
// states w (inflow states): p_j = |x_j|^2 + |x_{n+j}|^2 / scale^2 (j < n), p_{n+k} = |w_k|^2 / scale^2 (an inflow
// state acts like a velocity),
// normalised to sum 1 (scale ~ |eta|).
std::vector<double> modal_participation(const Eigen::VectorXcd& x, int n, double scale, int extra = 0);

struct IdentifiedExponent {
  CharacteristicExponent exponent;
  int mode = -1;                     // index into the basis
  std::vector<double> participation; // one per mode, sums to 1
  double frequency = 0.0;            // per rev, resolved (sign of the branch kept)
  double damping = 0.0;              // Re eta, per rev
};
std::vector<IdentifiedExponent> identify_modes(const std::vector<CharacteristicExponent>& exponents,
                                               const std::vector<double>& mode_frequencies,
                                               double period = 6.283185307179586);

}  // namespace imra::solve
