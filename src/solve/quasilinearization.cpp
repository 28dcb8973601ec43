#include "solve/quasilinearization.hpp"

#include <algorithm>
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
                                    const QuasilinearizationOptions& o, QuasilinearizationChord* chord) {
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
  // The chord phase: from the first iteration while the reused Jacobians contract the residual;
  // once Newton has taken over it keeps the solve (and its last linearization is kept for the next).
  bool chord_phase = chord && static_cast<int>(chord->jacobians.size()) == N;
  double previous_r = -1.0;  // max |R| of the previous chord iterate (none yet)
  // Magnus: each solve starts its step doubling at half the previous solve's step count, so that
  // it usually takes two tries (that count and its check) instead of the whole doubling from 64.
  MagnusOptions magnus;
  for (int it = 1; it <= o.max_iterations; ++it) {
    // Converged? The residual alone (evaluate) is far cheaper than the 72 linearizations.
    std::vector<Eigen::VectorXd> res(static_cast<size_t>(N));
    par.for_each(N, eq, [&](int j, const BladeEquations& e) {
      res[static_cast<size_t>(j)] = e.evaluate_state(r.state(j), r.rate(j), r.psi[static_cast<size_t>(j)], f).residual;
    });
    double max_r = 0.0;
    for (const Eigen::VectorXd& v : res) max_r = std::max(max_r, v.cwiseAbs().maxCoeff());
    if (max_r <= o.tolerance && it > 1) {
      r.history.push_back({it, max_r, 0.0, "converged"});
      r.converged = true;
      return r;
    }
    // Chord step while the reused Jacobians still contract the residual fast enough.
    const bool use_chord = chord_phase && (previous_r < 0.0 || max_r <= chord->contraction * previous_r);
    chord_phase = use_chord;
    std::vector<Eigen::MatrixXd> A(static_cast<size_t>(N));
    std::vector<Eigen::VectorXd> b(static_cast<size_t>(N));
    std::vector<StateLinearization> lin(static_cast<size_t>(N));
    par.for_each(N, eq, [&](int j, const BladeEquations& e) {
      const size_t k = static_cast<size_t>(j);
      if (use_chord) {
        // The old K, C, M about the current iterate with its own residual: b = rate(0).
        StateLinearization& c = lin[k];
        c = chord->jacobians[k];
        c.x = r.state(j);
        c.xdot = r.rate(j);
        c.blade.residual = res[k];
        c.b = c.rate(Eigen::VectorXd::Zero(c.x.size()));
      } else {
        lin[k] = e.linearize_state(r.state(j), r.rate(j), r.psi[k], f);
      }
      A[k] = lin[k].A;
      b[k] = lin[k].b;
    });
    if (chord) {
      if (use_chord) {
        ++chord->chord_iterations;
        previous_r = max_r;
      } else {
        ++chord->newton_iterations;
        chord->jacobians = lin;
      }
    }
    ode.relative_tolerance = std::clamp(o.forcing * max_r, o.ode_tolerance, std::max(o.ode_tolerance, 1e-6));
    ode.absolute_tolerance = 1e-3 * ode.relative_tolerance;
    const LinearPeriodicSolution s = solve_linear_periodic(A, b, ode, column_threads, o.magnus ? &magnus : nullptr);
    magnus.initial_steps = std::max(magnus.initial_steps, s.steps_per_period / 2);
    double dx = 0.0;
    for (int j = 0; j < N; ++j) {
      const Eigen::VectorXd& x = s.x[static_cast<size_t>(j)];
      dx = std::max(dx, (x - r.state(j)).cwiseAbs().maxCoeff());
      // x' of the new iterate from the linear equation itself.
      r.set_state(j, x, lin[static_cast<size_t>(j)].rate(x));
    }
    r.history.push_back({it, max_r, dx, use_chord ? "chord" : ""});
    if (max_r <= o.tolerance && dx <= o.tolerance) {
      r.converged = true;
      return r;
    }
  }
  return r;
}

}  // namespace imra::solve
