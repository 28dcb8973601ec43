#pragma once
// The periodic blade response at uniform azimuths, with how it was found, and
// the rotor loads it puts on the hub (doc/theory/periodic-response.md).
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "solve/blade_equations.hpp"

namespace imra::solve {

struct IterationRecord {
  int iteration = 0;
  double residual = 0.0;    // max |R| (modal residual) or the method's own measure
  double correction = 0.0;  // max |dx| of the update
  std::string note;
};

struct PeriodicResponse {
  std::string method;               // "harmonic balance", "quasilinearization", "time integration"
  bool converged = false;
  double tolerance = 0.0;
  std::vector<IterationRecord> history;
  std::vector<double> psi;          // N uniform azimuths over one revolution
  Eigen::MatrixXd y, yd, ydd;       // n x N modal coordinates and their rates
  Eigen::MatrixXd w, wd;            // extra states of the state form and their rates (none yet: 0 rows)
  int size() const { return static_cast<int>(y.rows()); }
  int points() const { return static_cast<int>(y.cols()); }
  // The first-order state x = (y, y', w) at azimuth j and its rate x' = (y', y'', w')
  // (BladeEquations, "first-order state form"), and the response set from them.
  Eigen::VectorXd state(int j) const;
  Eigen::VectorXd rate(int j) const;
  void set_state(int j, const Eigen::VectorXd& x, const Eigen::VectorXd& xdot);
};

// The same response resampled at N uniform azimuths through its Fourier series
// (harmonics up to N/2 of the source grid).
PeriodicResponse resample(const PeriodicResponse& r, int points);

// Steady rotor loads (all blades) in the shaft frame (x aft, y toward the
// advancing side, z up), force / (rho pi R^2 (Omega R)^2) and moment
// / (rho pi R^3 (Omega R)^2): C_H, C_Y, C_T and the roll, pitch, torque moments.
struct RotorLoads {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
};
// The blade's hub loads rotated to the shaft frame at each azimuth.
HubLoads to_shaft_frame(const HubLoads& rotating, double psi);
RotorLoads rotor_loads(const BladeEquations& eq, const PeriodicResponse& r, const FlightState& f);

// Max |R| over the azimuths of the response (the equations' own residual).
double max_residual(const BladeEquations& eq, const PeriodicResponse& r, const FlightState& f);

}  // namespace imra::solve
