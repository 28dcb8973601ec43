#include "solve/constant_coefficient.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace imra::solve {

std::string axisymmetry_violation(const FlightState& f) {
  const auto& s = f.stream;
  const auto& c = f.controls;
  const auto pair = [](const char* what, const char* a, double x, const char* b, double y) {
    char t[160];
    std::snprintf(t, sizeof t, "%s (%s = %.3g, %s = %.3g)", what, a, x, b, y);
    return std::string(t);
  };
  if (s.mu_x != 0.0 || s.mu_y != 0.0) return pair("in-plane free stream", "mu_x", s.mu_x, "mu_y", s.mu_y);
  if (s.inflow.kx != 0.0 || s.inflow.ky != 0.0)
    return pair("first-harmonic inflow", "kx", s.inflow.kx, "ky", s.inflow.ky);
  if (c.theta1c != 0.0 || c.theta1s != 0.0) return pair("cyclic pitch", "theta1c", c.theta1c, "theta1s", c.theta1s);
  return "";
}

ConstantSystem constant_state_matrix(const BladeEquations& eq, const FlightState& f, const PeriodicResponse& r,
                                     const std::vector<double>& azimuths, const ParallelEquations* parallel) {
  // The steady response: the mean over the azimuths (a steady response has y' = y'' = 0).
  const Eigen::VectorXd y = r.y.rowwise().mean(), yd = r.yd.rowwise().mean(), ydd = r.ydd.rowwise().mean();
  ConstantSystem c;
  c.response_variation = (r.y.colwise() - y).cwiseAbs().maxCoeff() / std::max(y.cwiseAbs().maxCoeff(), 1e-12);
  const Eigen::VectorXd x = eq.state(y, yd), xdot = eq.state(yd, ydd);
  std::vector<Eigen::MatrixXd> A(azimuths.size());
  (parallel ? *parallel : serial_equations())
      .for_each(static_cast<int>(azimuths.size()), eq, [&](int k, const BladeEquations& e) {
        A[static_cast<size_t>(k)] = e.linearize_state(x, xdot, azimuths[static_cast<size_t>(k)], f).A;
      });
  c.A = A.front();
  const double scale = std::max(c.A.cwiseAbs().maxCoeff(), 1e-300);
  for (size_t k = 1; k < A.size(); ++k) c.variation = std::max(c.variation, (A[k] - c.A).cwiseAbs().maxCoeff() / scale);
  c.constant = c.variation <= kConstantTolerance;
  if (!c.constant) {
    char b[160];
    std::snprintf(b, sizeof b, "A varies with the azimuth by %.2e of its largest entry (accepted: %.0e)", c.variation,
                  kConstantTolerance);
    c.reason = b;
  }
  return c;
}

std::vector<CharacteristicExponent> constant_system_exponents(const Eigen::MatrixXd& A, double period) {
  Eigen::EigenSolver<Eigen::MatrixXd> es(A);
  if (es.info() != Eigen::Success) throw SolverError("stability: eigenvalues of the constant state matrix failed");
  std::vector<CharacteristicExponent> out;
  for (Eigen::Index k = 0; k < es.eigenvalues().size(); ++k) {
    CharacteristicExponent c;
    const std::complex<double> s = es.eigenvalues()[k];
    c.multiplier = std::exp(s * period);
    // ln of the multiplier, without forming it: Re exact, Im reduced to (-pi/T, pi/T].
    const double step = 2.0 * 3.14159265358979323846 / period;
    double im = s.imag() - step * std::round(s.imag() / step);
    if (im <= -0.5 * step) im += step;
    c.exponent = {s.real(), im};
    c.eigenvector = es.eigenvectors().col(k);
    c.exact_frequency = s.imag();
    out.push_back(c);
  }
  sort_least_stable_first(out);
  return out;
}

}  // namespace imra::solve
