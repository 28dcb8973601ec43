#pragma once
// The one transition-matrix integrator (doc/theory/floquet.md,
// doc/theory/periodic-response.md): for a linear periodic system x' = A(psi) x,
// Phi' = A Phi with Phi(0) = I, integrated column by column with CVODE (BDF,
// dense Newton with the exact Jacobian A; solve/cvode_integrator.hpp), the
// columns in parallel threads (solve/parallel_for.hpp; the same numbers for any
// number of threads: each column is one independent integration). Phi is
// returned at requested azimuths. Floquet stability takes Phi(T); the periodic
// solution of quasilinearization takes Phi at every sample azimuth.
#include <Eigen/Dense>
#include <functional>
#include <vector>

#include "solve/cvode_integrator.hpp"

namespace imra::solve {

// Fills A (n x n) at azimuth psi.
using PeriodicMatrix = std::function<void(double psi, Eigen::MatrixXd& A)>;

struct TransitionHistory {
  std::vector<Eigen::MatrixXd> phi;  // Phi at each requested azimuth
  long steps = 0;                    // CVODE steps, all columns
};

// Phi(psi_k) at the increasing azimuths `times` (> 0; the last is the stop
// time). Throws SolverError naming the failing column.
TransitionHistory transition_history(const PeriodicMatrix& A, int n, const std::vector<double>& times,
                                     const OdeOptions& o, int threads);

}  // namespace imra::solve
