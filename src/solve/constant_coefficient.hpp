#pragma once
// The characteristic exponents of a time-invariant linearized system
// (doc/theory/constant-coefficient-exponents.md): in an axisymmetric condition
// (no in-plane free stream, no first-harmonic inflow, no cyclic pitch) nothing
// in the blade equations depends on the azimuth, the periodic response is
// steady and the linearized system x' = A x has constant coefficients. Its
// transition matrix over a period is exp(A T), so its Floquet exponents are the
// eigenvalues of A: one eigenproblem instead of the 2n-column transition matrix.
// The condition is read from the flight state; that A really is constant is
// checked by linearizing at two azimuths.
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "solve/blade_equations.hpp"
#include "solve/floquet.hpp"
#include "solve/parallel_equations.hpp"
#include "solve/periodic_response.hpp"

namespace imra::solve {

// Why the flight state is not axisymmetric ("" if it is): mu_x, mu_y, the Drees
// weights kx, ky and the cyclic pitch theta1c, theta1s must all be zero.
std::string axisymmetry_violation(const FlightState& f);

// A linearized about the azimuthal mean of the response (its steady value) at
// each of `azimuths`, and whether they agree to round-off.
struct ConstantSystem {
  Eigen::MatrixXd A;              // at the first azimuth
  double variation = 0.0;         // max |A(psi_k) - A(psi_0)| / max |A(psi_0)|
  double response_variation = 0;  // max |y(psi) - mean y| / max(|mean y|, 1e-12) of the response
  bool constant = false;          // variation <= kConstantTolerance
  std::string reason;             // when not constant: what varies
};

// The relative variation of A over the azimuths accepted as round-off.
inline constexpr double kConstantTolerance = 1e-12;
// Azimuths at which A is sampled (rad): 0 and 1 rad. A harmonic cos(k psi) or sin(k psi)
// (k = 1, 2, ...) takes different values at the two, since k rad is never a multiple of
// 2 pi; so any single harmonic of a varying A shows (doc/theory/constant-coefficient-exponents.md).
inline const std::vector<double> kCheckAzimuths = {0.0, 1.0};

ConstantSystem constant_state_matrix(const BladeEquations& eq, const FlightState& f, const PeriodicResponse& r,
                                     const std::vector<double>& azimuths = kCheckAzimuths,
                                     const ParallelEquations* parallel = nullptr);

// The exponents of x' = A x over the period T: eta = the eigenvalues of A, given in the
// form the Floquet route gives them (multiplier exp(eta T), exponent ln(multiplier) / T
// with its imaginary part modulo 2 pi / T), so that the same identification resolves both.
std::vector<CharacteristicExponent> constant_system_exponents(const Eigen::MatrixXd& A,
                                                              double period = 6.283185307179586);

}  // namespace imra::solve
