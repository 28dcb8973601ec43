#include "solve/magnus_transition.hpp"

#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <cmath>
#include <string>

#include "solve/parallel_for.hpp"
#include "solve/solver_error.hpp"

namespace imra::solve {

namespace {

// One step's Magnus exponent Omega on [t, t + h] (doc/theory/floquet.md, "Magnus integrator").
// Order 4: two Gauss points and one commutator. Order 6: three Gauss points,
//   B1 = h A2, B2 = (sqrt(15) h / 3)(A3 - A1), B3 = (10 h / 3)(A3 - 2 A2 + A1),
//   Omega = B1 + B3 / 12 + [-20 B1 - B3 + [B1, B2], B2 - [B1, 2 B3 + [B1, B2]] / 60] / 240.
struct MagnusStep {
  int order;
  Eigen::MatrixXd A1, A2, A3, B1, B2, B3, C, D;
  MagnusStep(int order, int n) : order(order), A1(n, n), A2(n, n), A3(n, n), B1(n, n), B2(n, n), B3(n, n), C(n, n), D(n, n) {}
  void omega(const PeriodicMatrix& A, double t, double h, Eigen::MatrixXd& out) {
    if (order == 4) {
      const double c = std::sqrt(3.0) / 6.0, k2 = std::sqrt(3.0) / 12.0;
      A(t + (0.5 - c) * h, A1);
      A(t + (0.5 + c) * h, A2);
      out.noalias() = (0.5 * h) * (A1 + A2);
      out.noalias() += (k2 * h * h) * (A2 * A1);
      out.noalias() -= (k2 * h * h) * (A1 * A2);
      return;
    }
    const double c = std::sqrt(15.0) / 10.0;
    A(t + (0.5 - c) * h, A1);
    A(t + 0.5 * h, A2);
    A(t + (0.5 + c) * h, A3);
    B1 = h * A2;
    B2 = (std::sqrt(15.0) * h / 3.0) * (A3 - A1);
    B3 = (10.0 * h / 3.0) * (A3 - 2.0 * A2 + A1);
    C.noalias() = B1 * B2;
    C.noalias() -= B2 * B1;  // [B1, B2]
    D = 2.0 * B3 + C;
    A3.noalias() = B1 * D;
    A3.noalias() -= D * B1;  // [B1, 2 B3 + [B1, B2]]
    D = B2 - A3 / 60.0;      // right operand
    A1 = -20.0 * B1 - B3 + C;  // left operand
    out = B1 + B3 / 12.0;
    out.noalias() += (1.0 / 240.0) * (A1 * D);
    out.noalias() -= (1.0 / 240.0) * (D * A1);
  }
};

// A diagonal similarity D (powers of two) that balances the row and column norms of M
// (Parlett and Reinsch 1969, without permutations): D^-1 M D has the eigenvalues of M and far
// smaller norms when M couples states of different scales (displacements and rates of modes up to
// tens per rev). exp(Omega) = D exp(D^-1 Omega D) D^-1 exactly (multiplying by powers of two is exact);
// it lets the matrix exponential use a lower Pade degree and fewer squarings.
Eigen::VectorXd balancing(Eigen::MatrixXd M) {
  const int n = static_cast<int>(M.rows());
  Eigen::VectorXd d = Eigen::VectorXd::Ones(n);
  for (int sweep = 0; sweep < 32; ++sweep) {
    bool changed = false;
    for (int i = 0; i < n; ++i) {
      const double c = M.col(i).cwiseAbs().sum() - std::abs(M(i, i)), r = M.row(i).cwiseAbs().sum() - std::abs(M(i, i));
      if (!(c > 1e-150 && r > 1e-150)) continue;  // a decoupled state (or nearly): leave it
      const double f = std::exp2(std::clamp(std::round(0.5 * std::log2(r / c)), -32.0, 32.0));
      if (c * f + r / f < 0.95 * (c + r) && std::abs(std::log2(d[i] * f)) <= 256.0) {
        d[i] *= f;
        M.col(i) *= f;
        M.row(i) /= f;
        changed = true;
      }
    }
    if (!changed) break;
  }
  return d;
}

// The propagator from t_start to each output of `times` (increasing, > t_start) with `per_period`
// steps per `period`, each output interval [t_k-1, t_k] divided into
// max(1, round(per_period (t_k - t_k-1) / period)) equal steps.
std::vector<Eigen::MatrixXd> march(const PeriodicMatrix& A, int n, double t_start, const std::vector<double>& times,
                                   double period, int per_period, int order, const Eigen::VectorXd& d, long& steps) {
  MagnusStep step(order, n);
  Eigen::MatrixXd phi = Eigen::MatrixXd::Identity(n, n), omega(n, n), next(n, n);
  std::vector<Eigen::MatrixXd> out;
  out.reserve(times.size());
  double t0 = t_start;
  for (double t1 : times) {
    const int m = std::max(1, static_cast<int>(std::lround(per_period * (t1 - t0) / period)));
    const double h = (t1 - t0) / m;
    for (int i = 0; i < m; ++i) {
      step.omega(A, t0 + i * h, h, omega);
      // exp(Omega) Phi = D exp(D^-1 Omega D) D^-1 Phi
      omega = d.cwiseInverse().asDiagonal() * omega * d.asDiagonal();
      next.noalias() = omega.exp() * (d.cwiseInverse().asDiagonal() * phi);
      phi.noalias() = d.asDiagonal() * next;
    }
    steps += m;
    out.push_back(phi);
    t0 = t1;
  }
  return out;
}

// Phi at the outputs, the interval cut in two segments marched concurrently from the identity:
// [0, s] and [s, t_last] with s the output nearest t_last / 2 (t_last / 2 itself when there is
// one output), Phi(t) = Phi(t, s) Phi(s) beyond s. The cut depends on the outputs only, never on
// the thread count, so the numbers are the same for any number of threads.
std::vector<Eigen::MatrixXd> march_segments(const PeriodicMatrix& A, int n, const std::vector<double>& times,
                                            int per_period, int order, const Eigen::VectorXd& d, int threads,
                                            long& steps) {
  const double period = times.back();
  std::vector<double> first, second;
  size_t cut = 0;  // outputs [0, cut) in the first segment
  double s = 0.5 * period;
  if (times.size() > 1) {
    for (size_t k = 0; k + 1 < times.size(); ++k)
      if (std::abs(times[k] - 0.5 * period) < std::abs(times[cut] - 0.5 * period)) cut = k;
    s = times[cut];
    ++cut;
    first.assign(times.begin(), times.begin() + static_cast<long>(cut));
  } else {
    first = {s};
  }
  second.assign(times.begin() + static_cast<long>(cut), times.end());
  std::vector<std::vector<Eigen::MatrixXd>> seg(2);
  long counted[2] = {0, 0};
  parallel_for(2, threads, [&](int k) {
    seg[static_cast<size_t>(k)] = k == 0 ? march(A, n, 0.0, first, period, per_period, order, d, counted[0])
                                         : march(A, n, s, second, period, per_period, order, d, counted[1]);
  });
  steps += counted[0] + counted[1];
  const Eigen::MatrixXd phi_s = seg[0].back();  // Phi(s)
  std::vector<Eigen::MatrixXd> out;
  if (times.size() > 1) out = std::move(seg[0]);
  for (const Eigen::MatrixXd& p : seg[1]) out.push_back(p * phi_s);
  return out;
}

}  // namespace

TransitionHistory magnus_transition_history(const PeriodicMatrix& A, int n, const std::vector<double>& times,
                                            const OdeOptions& o, const MagnusOptions& m) {
  if (times.empty() || !(times.front() > 0.0) || !std::is_sorted(times.begin(), times.end()))
    throw std::invalid_argument("magnus_transition_history: output azimuths must be > 0 and increasing");
  if (m.order != 4 && m.order != 6) throw std::invalid_argument("magnus_transition_history: order must be 4 or 6");
  const double richardson = m.order == 4 ? 15.0 : 63.0;  // 2^order - 1
  // The balancing of the magnitudes over the period, sum_k |A(psi_k)| at 8 azimuths: a coupling that
  // vanishes at one azimuth (a drive by sin psi at psi = 0) must not push a state's scale to the limits,
  // where the scaled Omega of the other azimuths would be huge.
  Eigen::MatrixXd A0(n, n), Ak(n, n);
  A0.setZero();
  for (int k = 0; k < 8; ++k) {
    A(times.back() * k / 8.0, Ak);
    A0 += Ak.cwiseAbs();
  }
  const Eigen::VectorXd d = balancing(A0);
  TransitionHistory h;
  int per_period = std::max(m.initial_steps, static_cast<int>(times.size()));
  std::vector<Eigen::MatrixXd> coarse = march_segments(A, n, times, per_period, m.order, d, m.threads, h.steps);
  std::string history;
  while (2 * per_period <= m.max_steps) {
    per_period *= 2;
    std::vector<Eigen::MatrixXd> fine = march_segments(A, n, times, per_period, m.order, d, m.threads, h.steps);
    // Order p: the error of the finer result is about (fine - coarse) / (2^p - 1).
    double ratio = 0.0;
    for (size_t k = m.check_last_only ? times.size() - 1 : 0; k < times.size(); ++k) {
      const double scale = o.relative_tolerance * fine[k].cwiseAbs().maxCoeff() + o.absolute_tolerance;
      ratio = std::max(ratio, (fine[k] - coarse[k]).cwiseAbs().maxCoeff() / richardson / scale);
    }
    history += " " + std::to_string(per_period) + ": " + std::to_string(ratio);
    if (ratio <= 1.0) {
      h.phi = std::move(fine);
      h.steps_per_period = per_period;
      return h;
    }
    coarse = std::move(fine);
  }
  throw SolverError("Magnus transition matrix: tolerance not reached with " + std::to_string(per_period) +
                    " steps per period (steps: error estimate / tolerance," + history + ")");
}

}  // namespace imra::solve
