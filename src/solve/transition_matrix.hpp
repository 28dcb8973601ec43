#pragma once
// The one transition-matrix integrator (doc/theory/floquet.md, "Integrator";
// doc/theory/periodic-response.md): for a linear periodic system x' = A(psi) x,
// Phi' = A Phi with Phi(0) = I. The n columns are integrated in a fixed number of
// column blocks, each block a matrix ODE Z' = A(psi) Z (n x m, one CVODE instance,
// Adams with functional iteration): A(psi) is evaluated once per right-hand side
// for the whole block instead of once per column, and no Newton matrix is formed.
// The blocks run in parallel threads (solve/parallel_for.hpp); the partition into
// blocks depends on n only, never on the thread count, so the numbers are the same
// for any number of threads. Phi is returned at requested azimuths. Floquet
// stability takes Phi(T); the periodic solution of quasilinearization takes Phi at
// every sample azimuth.
#include <Eigen/Dense>
#include <functional>
#include <vector>

#include "solve/cvode_integrator.hpp"

namespace imra::solve {

// Fills A (n x n) at azimuth psi.
using PeriodicMatrix = std::function<void(double psi, Eigen::MatrixXd& A)>;

struct TransitionHistory {
  std::vector<Eigen::MatrixXd> phi;  // Phi at each requested azimuth
  long steps = 0;                    // CVODE steps, all blocks (Magnus: steps of all tries)
  int steps_per_period = 0;          // Magnus: the steps per period of the returned result
};

// Column blocks of the transition matrix: two (one per core of the reference machine),
// or one for a small system. Fixed, so that results do not depend on the thread count.
int transition_column_blocks(int n);

struct TransitionLayout {
  // Number of column blocks (0: transition_column_blocks(n)); n blocks of one column
  // each with Newton iteration is the column-by-column integrator of earlier versions
  // (kept for the benchmarks' side-by-side comparison).
  int column_blocks = 0;
  bool newton = false;  // Adams with Newton iteration and the exact Jacobian A (per column only)
};

// Phi(psi_k) at the increasing azimuths `times` (> 0; the last is the stop
// time). `o` gives the tolerances and the step limit (per block); the method is Adams.
// Throws SolverError naming the failing columns.
TransitionHistory transition_history(const PeriodicMatrix& A, int n, const std::vector<double>& times,
                                     const OdeOptions& o, int threads, const TransitionLayout& layout = {});

}  // namespace imra::solve
