#include "solve/floquet_modes.hpp"

#include <cmath>
#include <complex>
#include <stdexcept>

#include "solve/exponent_labels.hpp"

namespace imra::solve {

StateWeights blade_state_weights(const std::vector<double>& omega, int extra) {
  const int n = static_cast<int>(omega.size());
  StateWeights w;
  w.groups = n + extra;
  for (int j = 0; j < n; ++j) w.group.push_back(j), w.weight.push_back(omega[static_cast<size_t>(j)] * omega[static_cast<size_t>(j)]);
  for (int j = 0; j < n; ++j) w.group.push_back(j), w.weight.push_back(1.0);
  for (int e = 0; e < extra; ++e) w.group.push_back(n + e), w.weight.push_back(1.0);
  return w;
}

FloquetModeContent floquet_mode_content(const CharacteristicExponent& c, const std::vector<Eigen::MatrixXd>& samples,
                                        const std::vector<double>& omega, int extra) {
  return floquet_mode_content(c, samples, blade_state_weights(omega, extra));
}

FloquetModeContent floquet_mode_content(const CharacteristicExponent& c, const std::vector<Eigen::MatrixXd>& samples,
                                        const StateWeights& weights) {
  const int N = static_cast<int>(weights.group.size());
  if (c.eigenvector.size() != N)
    throw std::invalid_argument("floquet_mode_content: the eigenvector has " + std::to_string(c.eigenvector.size()) +
                                " components, the weights " + std::to_string(N));
  const int K = samples.empty() ? 1 : static_cast<int>(samples.size());
  // p(psi_k) = exp(-eta psi_k) Phi(psi_k) v, one column per sample azimuth.
  Eigen::MatrixXcd p(N, K);
  const double two_pi = 6.283185307179586;
  for (int k = 0; k < K; ++k) {
    const double psi = two_pi * k / K;
    const Eigen::VectorXcd x = samples.empty() ? c.eigenvector : Eigen::VectorXcd(samples[static_cast<size_t>(k)] * c.eigenvector);
    p.col(k) = std::exp(-c.exponent * psi) * x;
  }
  // Harmonics h = -floor((K-1)/2) .. floor(K/2) by the discrete Fourier transform.
  const int h0 = -((K - 1) / 2);
  // F(k, j): exp(-i h_j psi_k) / K, built once per K and thread (every exponent of a point has the same K).
  static thread_local Eigen::MatrixXcd F;
  if (F.rows() != K) {
    F.resize(K, K);
    for (int k = 0; k < K; ++k)
      for (int j = 0; j < K; ++j) F(k, j) = std::polar(1.0 / K, -(h0 + j) * two_pi * k / K);
  }
  const Eigen::MatrixXcd P = p * F;  // P(state, j): the amplitude of harmonic h0 + j
  // Energy per state group and harmonic (F2).
  const int groups = weights.groups;
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(groups, K);
  for (int j = 0; j < K; ++j)
    for (int i = 0; i < N; ++i) E(weights.group[static_cast<size_t>(i)], j) += weights.weight[static_cast<size_t>(i)] * std::norm(P(i, j));
  FloquetModeContent out;
  const Eigen::VectorXd share = E.rowwise().sum();
  const double total = share.sum();
  out.participation.resize(static_cast<size_t>(groups));
  for (int g = 0; g < groups; ++g) out.participation[static_cast<size_t>(g)] = total > 0 ? share[g] / total : 0.0;
  Eigen::Index m = 0, j = 0;
  share.maxCoeff(&m);
  E.row(m).maxCoeff(&j);
  out.mode = static_cast<int>(m);
  out.harmonic = h0 + static_cast<int>(j);
  if (samples.empty() && c.exact_frequency) out.harmonic = static_cast<int>(std::lround(*c.exact_frequency - c.exponent.imag()));
  out.frequency = c.exponent.imag() + out.harmonic;
  if (is_real_multiplier(c)) out.frequency = std::abs(out.frequency);  // a real solution's harmonics come in +- pairs
  return out;
}

}  // namespace imra::solve
