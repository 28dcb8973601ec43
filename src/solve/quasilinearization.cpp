#include "solve/quasilinearization.hpp"

#include <cmath>

#include "solve/linear_periodic.hpp"

namespace imra::solve {

std::vector<Eigen::MatrixXd> state_matrices(const BladeEquations& eq, const FlightState& f, const PeriodicResponse& r) {
  std::vector<Eigen::MatrixXd> A;
  for (int j = 0; j < r.points(); ++j)
    A.push_back(eq.linearize_state(r.state(j), r.rate(j), r.psi[static_cast<size_t>(j)], f).A);
  return A;
}

PeriodicResponse quasilinearization(const BladeEquations& eq, const FlightState& f, const PeriodicResponse& start,
                                    const QuasilinearizationOptions& o) {
  PeriodicResponse r = start.points() == o.azimuths ? start : resample(start, o.azimuths);
  r.method = "quasilinearization";
  r.converged = false;
  r.tolerance = o.tolerance;
  r.history.clear();
  const int N = o.azimuths;
  OdeOptions ode;
  ode.relative_tolerance = o.ode_tolerance;
  ode.absolute_tolerance = 1e-3 * o.ode_tolerance;
  for (int it = 1; it <= o.max_iterations; ++it) {
    // Converged? The residual alone (evaluate) is far cheaper than the 72 linearizations.
    double max_r = 0.0;
    for (int j = 0; j < N; ++j)
      max_r = std::max(
          max_r,
          eq.evaluate_state(r.state(j), r.rate(j), r.psi[static_cast<size_t>(j)], f).residual.cwiseAbs().maxCoeff());
    if (max_r <= o.tolerance && it > 1) {
      r.history.push_back({it, max_r, 0.0, "converged"});
      r.converged = true;
      return r;
    }
    std::vector<Eigen::MatrixXd> A(static_cast<size_t>(N));
    std::vector<Eigen::VectorXd> b(static_cast<size_t>(N));
    std::vector<StateLinearization> lin;
    for (int j = 0; j < N; ++j) {
      lin.push_back(eq.linearize_state(r.state(j), r.rate(j), r.psi[static_cast<size_t>(j)], f));
      A[static_cast<size_t>(j)] = lin.back().A;
      b[static_cast<size_t>(j)] = lin.back().b;
    }
    const LinearPeriodicSolution s = solve_linear_periodic(A, b, ode);
    double dx = 0.0;
    for (int j = 0; j < N; ++j) {
      const Eigen::VectorXd& x = s.x[static_cast<size_t>(j)];
      dx = std::max(dx, (x - r.state(j)).cwiseAbs().maxCoeff());
      // x' of the new iterate from the linear equation itself.
      r.set_state(j, x, lin[static_cast<size_t>(j)].rate(x));
    }
    r.history.push_back({it, max_r, dx, ""});
    if (max_r <= o.tolerance && dx <= o.tolerance) {
      r.converged = true;
      return r;
    }
  }
  return r;
}

}  // namespace imra::solve
