#pragma once
// The periodic solution of a linear periodic system (Celi 1992, Eqs. 42-44):
//   x' = A(psi) x + b(psi),  x(2 pi) = x(0),
// by the transition matrix: with Phi(psi) (Phi' = A Phi, Phi(0) = I) and the
// particular solution x_p (x_p(0) = 0),
//   x(0) = (I - Phi(2 pi))^-1 x_p(2 pi),   x(psi) = Phi(psi) x(0) + x_p(psi).
// A and b are given at N uniform azimuths and interpolated trigonometrically
// between them (fourier.hpp); the n + 1 columns [Phi | x_p] are the transition
// matrix of the augmented system z = (x, 1), z' = [A b; 0 0] z
// (solve/transition_matrix.hpp). The monodromy Phi(2 pi) is returned too: it is
// the Floquet transition matrix of the linearized system.
#include <Eigen/Dense>
#include <vector>

#include "solve/magnus_transition.hpp"
#include "solve/transition_matrix.hpp"

namespace imra::solve {

struct LinearPeriodicSolution {
  std::vector<Eigen::VectorXd> x;  // at the N sample azimuths
  Eigen::MatrixXd monodromy;       // Phi(2 pi)
  long steps = 0;
  int steps_per_period = 0;        // Magnus: of the returned result
};

// Throws SolverError if CVODE fails or I - Phi(2 pi) is singular (a multiplier at 1:
// no unique periodic solution).
// With `magnus`, [Phi | x_p] comes from the Magnus integrator with those options
// (solve/magnus_transition.hpp: step doubling to the tolerances of `o`; its threads are `threads`)
// instead of CVODE Adams.
LinearPeriodicSolution solve_linear_periodic(const std::vector<Eigen::MatrixXd>& A,
                                             const std::vector<Eigen::VectorXd>& b, const OdeOptions& o = {},
                                             int threads = 2, const MagnusOptions* magnus = nullptr);

}  // namespace imra::solve
