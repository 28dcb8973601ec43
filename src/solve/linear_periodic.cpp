#include "solve/linear_periodic.hpp"

#include <string>

#include "solve/solver_error.hpp"
#include "solve/fourier.hpp"

namespace imra::solve {

LinearPeriodicSolution solve_linear_periodic(const std::vector<Eigen::MatrixXd>& A,
                                             const std::vector<Eigen::VectorXd>& b, const OdeOptions& o, int threads, const MagnusOptions* magnus) {
  const int N = static_cast<int>(A.size()), n = static_cast<int>(A.front().rows());
  // Augmented system z = (x, 1): z' = [A b; 0 0] z.
  std::vector<Eigen::MatrixXd> Aa(static_cast<size_t>(N), Eigen::MatrixXd::Zero(n + 1, n + 1));
  for (int j = 0; j < N; ++j) {
    Aa[static_cast<size_t>(j)].topLeftCorner(n, n) = A[static_cast<size_t>(j)];
    Aa[static_cast<size_t>(j)].topRightCorner(n, 1) = b[static_cast<size_t>(j)];
  }
  const PeriodicInterpolant interp(Aa);
  std::vector<double> times;
  for (int j = 1; j <= N; ++j) times.push_back(kTwoPi * j / N);

  // [Phi | x_p] at every output azimuth, by Adams in column blocks: the system is oscillatory
  // and not stiff (doc/theory/floquet.md, "Integrator").
  TransitionHistory h;
  try {
    const PeriodicMatrix Am = [&interp](double t, Eigen::MatrixXd& M) { interp.evaluate(t, M); };
    if (magnus) {
      MagnusOptions m = *magnus;
      m.threads = threads;
      h = magnus_transition_history(Am, n + 1, times, o, m);
    } else {
      h = transition_history(Am, n + 1, times, o, threads);
    }
  } catch (const SolverError& e) {
    throw SolverError(std::string("linear periodic solution: ") + e.what());
  }

  LinearPeriodicSolution s;
  // Phi and x_p at output k (azimuth 2 pi (k+1)/N).
  auto Phi = [&](int k) -> Eigen::MatrixXd { return h.phi[static_cast<size_t>(k)].topLeftCorner(n, n); };
  auto xp = [&](int k) -> Eigen::VectorXd { return h.phi[static_cast<size_t>(k)].col(n).head(n); };
  s.monodromy = Phi(N - 1);
  const Eigen::VectorXd xpT = xp(N - 1);
  const Eigen::MatrixXd I_Phi = Eigen::MatrixXd::Identity(n, n) - s.monodromy;
  Eigen::FullPivLU<Eigen::MatrixXd> lu(I_Phi);
  if (lu.rank() < n)
    throw SolverError("linear periodic solution: I - Phi(2 pi) is singular (a characteristic multiplier at 1)");
  const Eigen::VectorXd x0 = lu.solve(xpT);
  s.x.assign(static_cast<size_t>(N), Eigen::VectorXd());
  s.x[0] = x0;
  for (int k = 0; k < N - 1; ++k)
    s.x[static_cast<size_t>(k + 1)] = Phi(k) * x0 + xp(k);
  s.steps = h.steps;
  s.steps_per_period = h.steps_per_period;
  return s;
}

}  // namespace imra::solve
