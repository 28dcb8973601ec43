#include "solve/rotor_inflow_stability.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

#include "solve/exponent_labels.hpp"
#include "solve/floquet_modes.hpp"
#include "solve/fourier.hpp"
#include "solve/quasilinearization.hpp"

namespace imra::solve {

std::string interblade_group_name(int p, int blades, bool real) {
  if (p == 0) return "collective";
  if (blades == 2) return "p = 1 (two blades)";
  if (real && 2 * p != blades) return "cyclic p = " + std::to_string(p) + " / " + std::to_string(blades - p);
  if (p == 1) return "regressive";
  if (p == blades - 1) return "progressive";
  if (2 * p == blades) return "differential";
  return "reactionless p = " + std::to_string(p);
}

const RotorExponent* RotorInflowStability::find(int mode, int group) const {
  const RotorExponent* best = nullptr;
  double share = -1.0;
  for (const RotorExponent& e : exponents) {
    if (e.mode != mode || e.group != group || e.frequency < 0.0) continue;
    const double s = e.participation[static_cast<size_t>(mode)] * e.group_share[static_cast<size_t>(group)];
    if (s > share) share = s, best = &e;
  }
  return best;
}

namespace {

// The rotor's states and their energy weights (doc/theory/floquet.md, "The harmonic content of a
// Floquet mode"), in the order of the labels: the modes summed over the blades, the K inflow
// states, then each blade's extra states (airfoil states) summed over the blades. Blade k's own states
// at [b k, b (k + 1)): (y, ydot, its extra states); the inflow states last.
StateWeights rotor_state_weights(const std::vector<double>& omega, int b, int N, int K) {
  const int n = static_cast<int>(omega.size()), extra = b - 2 * n;
  const StateWeights one = blade_state_weights(omega, extra);  // groups: n modes, then the extra states
  StateWeights w;
  w.groups = n + K + extra;
  for (int k = 0; k < N; ++k)
    for (int i = 0; i < b; ++i) {
      const int g = one.group[static_cast<size_t>(i)];
      w.group.push_back(g < n ? g : g + K);
      w.weight.push_back(one.weight[static_cast<size_t>(i)]);
    }
  for (int i = 0; i < K; ++i) w.group.push_back(n + i), w.weight.push_back(1.0);
  return w;
}

RotorExponent identify(const CharacteristicExponent& c, int b, int N, const std::vector<Eigen::MatrixXd>& samples,
                       const StateWeights& weights, const std::vector<std::string>& labels) {
  RotorExponent e;
  e.exponent = c;
  const FloquetModeContent content = floquet_mode_content(c, samples, weights);
  e.participation = content.participation;
  e.mode = content.mode;
  e.frequency = content.frequency;
  const Eigen::VectorXcd& v = c.eigenvector;
  // Blade k's part of v, each state scaled by the square root of its energy weight.
  auto blade_part = [&](int k) {
    Eigen::VectorXcd m = v.segment(b * k, b);
    for (int i = 0; i < b; ++i) m[i] *= std::sqrt(weights.weight[static_cast<size_t>(b * k + i)]);
    return m;
  };
  // The interblade phase groups: the discrete Fourier components of the blade parts over k.
  e.group_share.assign(static_cast<size_t>(N), 0.0);
  double gsum = 0.0;
  for (int p = 0; p < N; ++p) {
    Eigen::VectorXcd u = Eigen::VectorXcd::Zero(b);
    for (int k = 0; k < N; ++k) u += blade_part(k) * std::polar(1.0, -kTwoPi * p * k / N);
    e.group_share[static_cast<size_t>(p)] = u.squaredNorm();
    gsum += u.squaredNorm();
  }
  for (double& g : e.group_share) g = gsum > 0 ? g / gsum : 0.0;
  // A real exponent's eigenvector is real (up to a factor): its components p and N - p are conjugate,
  // of equal size, and one group; it is listed under the smaller p.
  if (is_real_multiplier(c))
    for (int p = 1; 2 * p < N; ++p) e.group_share[static_cast<size_t>(p)] += e.group_share[static_cast<size_t>(N - p)],
                                    e.group_share[static_cast<size_t>(N - p)] = 0.0;
  e.group = static_cast<int>(std::max_element(e.group_share.begin(), e.group_share.end()) - e.group_share.begin());
  e.label = labels[static_cast<size_t>(e.mode)] + " p=" + std::to_string(e.group);
  return e;
}

}  // namespace

RotorInflowStability rotor_inflow_stability(const BladeEquations& eq, const FlightState& f, const PeriodicResponse& r,
                                            const StabilityOptions& o) {
  const int n = eq.size(), N = eq.rotor().n_blades, S1 = eq.state_size();
  // The single blade's state: the blade's own states (the modes, and any rotating-frame extra states)
  // and the K fixed-frame inflow states at `w0`, which all the blades share.
  const int w0 = 2 * n, K = eq.inflow_count();
  if (K == 0) throw std::invalid_argument("rotor_inflow_stability: the blade must carry the inflow states");
  if (f.inflow_states.size() != K)
    throw std::invalid_argument("rotor_inflow_stability: the flight state has no inflow-state equations of the "
                                "blade's inflow states");
  std::vector<int> own;  // the blade's own states in its state vector
  for (int i = 0; i < S1; ++i)
    if (i < w0 || i >= w0 + K) own.push_back(i);
  const int b = static_cast<int>(own.size()), S = b * N + K;
  // One blade's share of the rotor loads (weights 1, 1), and none (0, 0): -M^-1 L^-1 alone.
  FlightState one = f, none = f;
  one.inflow_states.thrust_weight = one.inflow_states.moment_weight = 1.0;
  none.inflow_states.thrust_weight = none.inflow_states.moment_weight = 0.0;
  const PeriodicInterpolant A1(state_matrices(eq, one, r, o.parallel));
  const PeriodicInterpolant A0(state_matrices(eq, none, r, o.parallel));

  RotorInflowStability out;
  out.blades = N, out.modes = n, out.states = S;
  out.state_labels = eq.exponent_labels();
  // The rotor's state matrix at psi from the blade's at psi_k = psi + 2 pi k / N (doc/theory/dynamic-inflow.md):
  // blade k's own states at [b k, b (k + 1)), the inflow states last.
  auto rotor_matrix = [&](double psi, Eigen::MatrixXd& A) {
    A.setZero(S, S);
    Eigen::MatrixXd a1, a0;
    for (int k = 0; k < N; ++k) {
      const double psik = psi + kTwoPi * k / N;
      A1.evaluate(psik, a1);
      A0.evaluate(psik, a0);
      for (int i = 0; i < b; ++i) {
        for (int j = 0; j < b; ++j) A(b * k + i, b * k + j) = a1(own[i], own[j]);
        for (int j = 0; j < K; ++j) A(b * k + i, b * N + j) = a1(own[i], w0 + j);
      }
      for (int i = 0; i < K; ++i) {
        for (int j = 0; j < b; ++j) A(b * N + i, b * k + j) = a1(w0 + i, own[j]);
        for (int j = 0; j < K; ++j)
          A(b * N + i, b * N + j) += a1(w0 + i, w0 + j) - a0(w0 + i, w0 + j) + (k == 0 ? a0(w0 + i, w0 + j) : 0.0);
      }
    }
  };
  TransitionOptions to;
  to.relative_tolerance = o.relative_tolerance;
  to.absolute_tolerance = 1e-2 * o.relative_tolerance;
  to.threads = o.parallel ? o.parallel->threads() : 2;
  to.magnus = o.magnus;
  to.samples = r.points();  // the Floquet modes' harmonic content
  const TransitionMatrix T = transition_matrix(rotor_matrix, S, to);
  out.steps = T.steps;
  const StateWeights weights = rotor_state_weights(eq.mode_frequencies(), b, N, K);
  for (const CharacteristicExponent& c : characteristic_exponents(T.phi))
    out.exponents.push_back(identify(c, b, N, T.samples, weights, out.state_labels));
  return out;
}

}  // namespace imra::solve
