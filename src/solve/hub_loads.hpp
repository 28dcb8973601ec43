#pragma once
// The vibratory hub loads of the N-bladed rotor from the periodic response of one blade
// (doc/theory/vibratory-hub-loads.md): the blade's root loads over the azimuth in the
// rotating hub frame, the sum over the N identical blades (blade k at psi + 2 pi k / N)
// in the shaft frame, and its steady and pN/rev harmonics. Only the harmonics pN survive
// the sum; the others are computed too and their largest magnitude is kept (it must be
// round-off).
#include <Eigen/Dense>
#include <vector>

#include "solve/blade_equations.hpp"
#include "solve/periodic_response.hpp"

namespace imra::solve {

// The six load components in the order (force x, y, z, moment x, y, z): in the rotating
// hub frame (x outward along the blade, y in the direction of rotation, z up the shaft)
// for the root loads, in the shaft frame (x aft, y toward the advancing side, z up) for the
// hub loads. Coefficients as RotorLoads: force / (rho pi R^2 (Omega R)^2), moment
// / (rho pi R^3 (Omega R)^2), moments about the hub centre. Root loads are per blade.
using LoadVector = Eigen::Matrix<double, 6, 1>;

struct HubHarmonic {
  int order = 0;  // the harmonic, p N per rev
  LoadVector cos = LoadVector::Zero(), sin = LoadVector::Zero();
  LoadVector amplitude() const { return (cos.array().square() + sin.array().square()).sqrt(); }
};

struct VibratoryHubLoads {
  int blades = 0;
  std::vector<double> psi;     // azimuths of the reference blade (rad), uniform over one revolution
  Eigen::MatrixXd root;        // 6 x points: one blade's root loads on the hub, rotating frame
  Eigen::MatrixXd hub;         // 6 x points: the rotor's hub loads, shaft frame, at the reference blade's azimuth
  LoadVector steady = LoadVector::Zero();
  std::vector<HubHarmonic> harmonics;  // p N/rev, p = 1, 2, ...
  int highest_harmonic = 0;            // the highest harmonic the grid resolves (points / 2 - 1)
  double other_harmonics = 0.0;        // max |cos|, |sin| over the non-pN harmonics and components
  double scale = 0.0;                  // max |hub| over the azimuths and components (for relative measures)
};

// `multiples`: the pN/rev harmonics kept, p = 1..multiples (those the grid resolves).
// The blades' azimuths are exact grid points when N divides the number of azimuths;
// otherwise the root loads between grid points are their trigonometric interpolant.
VibratoryHubLoads vibratory_hub_loads(const BladeEquations& eq, const PeriodicResponse& r, const FlightState& f,
                                      int multiples);

}  // namespace imra::solve
