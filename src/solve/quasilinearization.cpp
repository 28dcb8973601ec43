#include "solve/quasilinearization.hpp"

#include <cmath>

#include "solve/linear_periodic.hpp"

namespace imra::solve {

std::vector<Eigen::MatrixXd> state_matrices(const BladeEquations& eq, const FlightState& f, const PeriodicResponse& r,
                                            const ParallelEquations* parallel) {
  std::vector<Eigen::MatrixXd> A(static_cast<size_t>(r.points()));
  (parallel ? *parallel : serial_equations()).for_each(r.points(), eq, [&](int j, const BladeEquations& e) {
    A[static_cast<size_t>(j)] = e.linearize_state(r.state(j), r.rate(j), r.psi[static_cast<size_t>(j)], f).A;
  });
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
  const ParallelEquations& par = o.parallel ? *o.parallel : serial_equations();
  const int column_threads = o.parallel ? o.parallel->threads() : 2;
  for (int it = 1; it <= o.max_iterations; ++it) {
    // Converged? The residual alone (evaluate) is far cheaper than the 72 linearizations.
    std::vector<double> res(static_cast<size_t>(N));
    par.for_each(N, eq, [&](int j, const BladeEquations& e) {
      res[static_cast<size_t>(j)] =
          e.evaluate_state(r.state(j), r.rate(j), r.psi[static_cast<size_t>(j)], f).residual.cwiseAbs().maxCoeff();
    });
    double max_r = 0.0;
    for (double v : res) max_r = std::max(max_r, v);
    if (max_r <= o.tolerance && it > 1) {
      r.history.push_back({it, max_r, 0.0, "converged"});
      r.converged = true;
      return r;
    }
    std::vector<Eigen::MatrixXd> A(static_cast<size_t>(N));
    std::vector<Eigen::VectorXd> b(static_cast<size_t>(N));
    std::vector<StateLinearization> lin(static_cast<size_t>(N));
    par.for_each(N, eq, [&](int j, const BladeEquations& e) {
      const size_t k = static_cast<size_t>(j);
      lin[k] = e.linearize_state(r.state(j), r.rate(j), r.psi[k], f);
      A[k] = lin[k].A;
      b[k] = lin[k].b;
    });
    const LinearPeriodicSolution s = solve_linear_periodic(A, b, ode, column_threads);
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
