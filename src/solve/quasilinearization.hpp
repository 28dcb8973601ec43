#pragma once
// Periodic response by quasilinearization (Celi 1992, Eqs. 41-44): Newton's
// method in function space. About the current iterate (y_k, y_k', y_k'') the
// implicit equations R(y, y', y'') = 0 are linearized,
//   M dy'' + C dy' + K dy = -R_k,   M, C, K = dR/d(y'', y', y) at the iterate,
// and the linear periodic system for x = (y, y') is solved with the periodicity
// condition through the transition matrix (linear_periodic.hpp). Stops when
// max |R| and max |dx| are below the tolerance; the history is kept.
#include "model/forward_flight.hpp"
#include "solve/blade_equations.hpp"
#include "solve/parallel_equations.hpp"
#include "solve/periodic_response.hpp"

namespace imra::solve {

struct QuasilinearizationOptions {
  int azimuths = 72;
  double tolerance = 1e-8;
  int max_iterations = 30;
  double ode_tolerance = 1e-10;
  // Inexact Newton (doc/theory/periodic-response.md, "Inexact linear solves"): the linear periodic
  // solve of an iterate with max |R| = r at relative tolerance clamp(forcing r, ode_tolerance, 1e-6);
  // 0: always ode_tolerance.
  double forcing = 1e-4;
  // The linear periodic solves' [Phi | x_p] by the Magnus integrator (sixth order; doc/theory/floquet.md,
  // "Magnus integrator"), or (false) by CVODE Adams in column blocks.
  bool magnus = true;
  // Threads of the azimuth loops and of the transition-matrix columns (null: one thread for
  // the loops, two for the columns, as before).
  const ParallelEquations* parallel = nullptr;
};

// The chord method across successive solves (doc/theory/periodic-response.md, "Chord
// iterations"): the linearizations K, C, M (and so A(psi)) of an earlier solve, reused with the
// residuals of the current iterate while they shrink fast enough. Empty: the first solve fills it.
struct QuasilinearizationChord {
  std::vector<StateLinearization> jacobians;  // one per azimuth, from the last Newton iteration
  double contraction = 0.25;  // a chord iteration must cut max |R| at least this much, else Newton
  int chord_iterations = 0;   // counters over all solves that used this object
  int newton_iterations = 0;
};

// From `start` (any grid: resampled to the options' azimuths). The returned
// response has converged == false (and its history) if the tolerance was not met.
// With `chord`, an iteration reuses chord->jacobians (when there are some, of the same number of
// azimuths) instead of linearizing, and falls back to Newton when max |R| did not fall by
// chord->contraction; convergence is judged on the true residual either way.
PeriodicResponse quasilinearization(const BladeEquations& eq, const FlightState& f, const PeriodicResponse& start,
                                    const QuasilinearizationOptions& o, QuasilinearizationChord* chord = nullptr);

// The linearized system x' = A(psi) x, x = (y, y'), at the azimuths of a response:
//   A = [0 I; -M^-1 K  -M^-1 C]
std::vector<Eigen::MatrixXd> state_matrices(const BladeEquations& eq, const FlightState& f,
                                            const PeriodicResponse& r, const ParallelEquations* parallel = nullptr);

}  // namespace imra::solve
