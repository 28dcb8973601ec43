#include "solve/transition_matrix.hpp"

#include <algorithm>
#include <memory>
#include <string>

#include "solve/parallel_for.hpp"

namespace imra::solve {

int transition_column_blocks(int n) { return n >= 8 ? 2 : 1; }

TransitionHistory transition_history(const PeriodicMatrix& A, int n, const std::vector<double>& times,
                                     const OdeOptions& o, int threads, const TransitionLayout& layout) {
  const int blocks = std::clamp(layout.column_blocks > 0 ? layout.column_blocks : transition_column_blocks(n), 1, n);
  if (layout.newton && blocks != n)
    throw std::invalid_argument("transition_history: Newton iteration is for column-by-column integration only");
  OdeOptions adams = o;
  adams.stiff = false;
  adams.fixed_point = !layout.newton;
  // Block b holds columns [first(b), first(b + 1)).
  auto first = [&](int b) { return static_cast<int>((static_cast<long>(n) * b) / blocks); };
  std::vector<OdeSolution> sol(static_cast<size_t>(blocks));
  parallel_for(blocks, threads, [&](int b) {
    const int c0 = first(b), m = first(b + 1) - c0;
    OdeProblem p;
    p.size = n * m;
    auto work = std::make_shared<Eigen::MatrixXd>(n, n);
    // Z' = A(psi) Z, Z (n x m) stored column-major in the state vector.
    p.rhs = [&A, work, n, m](double t, const Eigen::VectorXd& z, Eigen::VectorXd& dz) {
      A(t, *work);
      dz.resize(n * m);
      Eigen::Map<Eigen::MatrixXd>(dz.data(), n, m).noalias() =
          *work * Eigen::Map<const Eigen::MatrixXd>(z.data(), n, m);
    };
    if (layout.newton) p.jacobian = [&A](double t, const Eigen::VectorXd&, Eigen::MatrixXd& J) { A(t, J); };
    Eigen::VectorXd z0 = Eigen::VectorXd::Zero(n * m);
    for (int k = 0; k < m; ++k) z0[k * n + c0 + k] = 1.0;
    try {
      sol[static_cast<size_t>(b)] = integrate_ode(p, 0.0, z0, times, adams);
    } catch (const SolverError& e) {
      const std::string cols = m == 1 ? "column " + std::to_string(c0)
                                      : "columns " + std::to_string(c0) + "-" + std::to_string(c0 + m - 1);
      throw SolverError("transition matrix, " + cols + ": " + e.what());
    }
  });
  TransitionHistory h;
  h.phi.assign(times.size(), Eigen::MatrixXd(n, n));
  for (int b = 0; b < blocks; ++b) {
    const int c0 = first(b), m = first(b + 1) - c0;
    const OdeSolution& s = sol[static_cast<size_t>(b)];
    for (size_t k = 0; k < times.size(); ++k)
      h.phi[k].middleCols(c0, m) = Eigen::Map<const Eigen::MatrixXd>(s.states[k].data(), n, m);
    h.steps += s.steps;
  }
  return h;
}

}  // namespace imra::solve
