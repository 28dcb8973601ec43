#include "solve/transition_matrix.hpp"

#include <memory>
#include <string>

#include "solve/parallel_for.hpp"

namespace imra::solve {

TransitionHistory transition_history(const PeriodicMatrix& A, int n, const std::vector<double>& times,
                                     const OdeOptions& o, int threads) {
  std::vector<OdeSolution> cols(static_cast<size_t>(n));
  parallel_for(n, threads, [&](int c) {
    OdeProblem p;
    p.size = n;
    auto work = std::make_shared<Eigen::MatrixXd>(n, n);
    p.rhs = [&A, work](double t, const Eigen::VectorXd& z, Eigen::VectorXd& dz) {
      A(t, *work);
      dz.noalias() = *work * z;
    };
    p.jacobian = [&A](double t, const Eigen::VectorXd&, Eigen::MatrixXd& J) { A(t, J); };
    Eigen::VectorXd z0 = Eigen::VectorXd::Zero(n);
    z0[c] = 1.0;
    try {
      cols[static_cast<size_t>(c)] = integrate_ode(p, 0.0, z0, times, o);
    } catch (const SolverError& e) {
      throw SolverError("transition matrix, column " + std::to_string(c) + ": " + e.what());
    }
  });
  TransitionHistory h;
  h.phi.assign(times.size(), Eigen::MatrixXd(n, n));
  for (size_t k = 0; k < times.size(); ++k)
    for (int c = 0; c < n; ++c) h.phi[k].col(c) = cols[static_cast<size_t>(c)].states[k];
  for (const auto& c : cols) h.steps += c.steps;
  return h;
}

}  // namespace imra::solve
