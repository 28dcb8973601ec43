#include "solve/magnus_transition.hpp"

#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <cmath>
#include <string>

#include "solve/solver_error.hpp"

namespace imra::solve {

namespace {

// Phi at the outputs with `per_period` steps per period, each output interval [t_k-1, t_k]
// divided into max(1, round(per_period (t_k - t_k-1) / t_last)) equal steps.
std::vector<Eigen::MatrixXd> march(const PeriodicMatrix& A, int n, const std::vector<double>& times, int per_period,
                                   long& steps) {
  const double c = std::sqrt(3.0) / 6.0, k2 = std::sqrt(3.0) / 12.0;
  Eigen::MatrixXd phi = Eigen::MatrixXd::Identity(n, n), A1(n, n), A2(n, n), omega(n, n), next(n, n);
  std::vector<Eigen::MatrixXd> out;
  out.reserve(times.size());
  double t0 = 0.0;
  const double period = times.back();
  for (double t1 : times) {
    const int m = std::max(1, static_cast<int>(std::lround(per_period * (t1 - t0) / period)));
    const double h = (t1 - t0) / m;
    for (int i = 0; i < m; ++i) {
      const double t = t0 + i * h;
      A(t + (0.5 - c) * h, A1);
      A(t + (0.5 + c) * h, A2);
      omega.noalias() = (0.5 * h) * (A1 + A2);
      omega.noalias() += (k2 * h * h) * (A2 * A1);
      omega.noalias() -= (k2 * h * h) * (A1 * A2);
      next.noalias() = omega.exp() * phi;
      phi.swap(next);
    }
    steps += m;
    out.push_back(phi);
    t0 = t1;
  }
  return out;
}

}  // namespace

TransitionHistory magnus_transition_history(const PeriodicMatrix& A, int n, const std::vector<double>& times,
                                            const OdeOptions& o, const MagnusOptions& m) {
  if (times.empty() || !(times.front() > 0.0) || !std::is_sorted(times.begin(), times.end()))
    throw std::invalid_argument("magnus_transition_history: output azimuths must be > 0 and increasing");
  TransitionHistory h;
  int per_period = std::max(m.initial_steps, static_cast<int>(times.size()));
  std::vector<Eigen::MatrixXd> coarse = march(A, n, times, per_period, h.steps);
  std::string history;
  while (2 * per_period <= m.max_steps) {
    per_period *= 2;
    std::vector<Eigen::MatrixXd> fine = march(A, n, times, per_period, h.steps);
    // Fourth order: the error of the finer result is about (fine - coarse) / 15.
    double ratio = 0.0;
    for (size_t k = 0; k < times.size(); ++k) {
      const double scale = o.relative_tolerance * fine[k].cwiseAbs().maxCoeff() + o.absolute_tolerance;
      ratio = std::max(ratio, (fine[k] - coarse[k]).cwiseAbs().maxCoeff() / 15.0 / scale);
    }
    history += " " + std::to_string(per_period) + ": " + std::to_string(ratio);
    if (ratio <= 1.0) {
      h.phi = std::move(fine);
      return h;
    }
    coarse = std::move(fine);
  }
  throw SolverError("Magnus transition matrix: tolerance not reached with " + std::to_string(per_period) +
                    " steps per period (steps: error estimate / tolerance," + history + ")");
}

}  // namespace imra::solve
