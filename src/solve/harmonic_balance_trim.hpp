#pragma once
// Trim of the rotor with its periodic response (doc/theory/trim.md): the
// unknowns are the harmonic-balance coefficients of the modal response and the
// trim variables (solve/trim.hpp); the residuals are the harmonic-balance
// residuals (the Fourier components of R over one revolution) and the trim
// equations, and Ceres solves them together (coupled trim), with the exact
// Jacobian of the response part (AD linearizations of the state form at the
// collocation azimuths) and forward differences in the few trim variables.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "solve/blade_equations.hpp"
#include "solve/parallel_equations.hpp"
#include "solve/periodic_response.hpp"
#include "solve/trim.hpp"

namespace imra::solve {

struct TrimIteration {
  int iteration = 0;
  double cost = 0.0, gradient = 0.0, step = 0.0;
};

struct TrimResult {
  bool converged = false;
  std::string message;               // Ceres' and IMRA's termination report
  std::vector<TrimIteration> history;
  Eigen::VectorXd variables, residuals;
  FlightState flight;
  PeriodicResponse response;         // at the harmonic-balance collocation azimuths
  Eigen::MatrixXd coefficients;      // n x (2H+1) harmonics of the modal coordinates
  RotorLoads loads;
  double response_residual = 0.0;    // max |Fourier component of R|
  double trim_residual = 0.0;        // max |trim residual|
  // d(trim residuals)/d(trim variables) with the response following (the Schur
  // complement of the coupled Jacobian at the solution): for trim corrections.
  Eigen::MatrixXd reduced_jacobian;
};

struct HarmonicBalanceOptions {
  int harmonics = 6;
  int azimuths = 0;          // collocation points (0: 4 H)
  double tolerance = 1e-8;   // response and trim residuals
  int max_iterations = 60;
  // Threads of the collocation loops (residuals, their Jacobian); null: one.
  const ParallelEquations* parallel = nullptr;
};

// `start`: coefficients (n x (2H+1)) and trim variables to start from (a
// previous sweep point); empty: zero response and the problem's guess.
TrimResult trim_harmonic_balance(const BladeEquations& eq, const TrimProblem& trim, const HarmonicBalanceOptions& o,
                                 const Eigen::MatrixXd* start_coefficients = nullptr,
                                 const Eigen::VectorXd* start_variables = nullptr);

}  // namespace imra::solve
