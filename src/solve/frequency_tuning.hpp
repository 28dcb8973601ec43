#pragma once
// TUNE: stiffness scale factors chosen by Ceres least squares so that rotating
// frequencies hit their targets (one factor per TUNE card, all solved together).
#include <string>
#include <vector>

#include "model/analysis_case.hpp"

namespace imra::solve {

struct TuningIteration {
  int iteration = 0;
  double cost = 0.0;         // 1/2 sum of squared frequency errors
  double error_norm = 0.0;   // sqrt(2 cost): the 2-norm of the frequency errors, per rev
};

struct TuningResult {
  bool converged = false;
  std::vector<double> factors;        // one per TUNE card, multiplying the stiffness
  std::vector<double> frequencies;    // reached, per rev, one per TUNE card
  std::vector<TuningIteration> history;
  std::string report;                 // Ceres' brief report
};

// Tolerance on the frequency error (per rev) for a tuning to count as converged.
inline constexpr double kTuneTolerance = 1e-8;

// Solves for the factors and applies them to `rotor.blade`. On failure the
// model is left untouched and `converged` is false.
TuningResult tune_frequencies(model::RotorModel& rotor, const std::vector<model::TuneTarget>& targets,
                              int n_elements, double pitch);

}  // namespace imra::solve
