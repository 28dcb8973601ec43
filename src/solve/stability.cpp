#include "solve/stability.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include "solve/fourier.hpp"
#include "solve/quasilinearization.hpp"

namespace imra::solve {

std::vector<ModeExponent> mode_exponents(const std::vector<IdentifiedExponent>& all,
                                         const std::vector<std::string>& labels,
                                         const std::vector<ModeExponent>* previous) {
  const int n = static_cast<int>(labels.size());
  std::vector<ModeExponent> out(static_cast<size_t>(n));
  std::vector<bool> used(all.size(), false);
  auto candidate = [&](size_t) { return true; };
  for (int m = 0; m < n; ++m) out[static_cast<size_t>(m)].mode = labels[static_cast<size_t>(m)];
  auto take = [&](int m, size_t k) {
    const IdentifiedExponent& e = all[k];
    ModeExponent& r = out[static_cast<size_t>(m)];
    r.real = e.damping;
    r.imag = e.exponent.exponent.imag();
    r.frequency = e.frequency;
    const double mag = std::hypot(e.damping, e.frequency);
    r.damping_ratio = mag > 0 ? -e.damping / mag : 0.0;
    r.participation = e.mode >= 0 ? e.participation[static_cast<size_t>(m)] : 0.0;
    r.found = true;
    used[k] = true;
  };
  if (previous && static_cast<int>(previous->size()) == n) {
    // Continuation: nearest exponent to the previous point's, greedy in order of distance.
    struct Pair { double d; int m; size_t k; };
    std::vector<Pair> pairs;
    for (int m = 0; m < n; ++m)
      for (size_t k = 0; k < all.size(); ++k)
        if (candidate(k) && (*previous)[static_cast<size_t>(m)].found) {
          const double d = std::hypot(all[k].damping - (*previous)[static_cast<size_t>(m)].real,
                                      all[k].frequency - (*previous)[static_cast<size_t>(m)].frequency);
          pairs.push_back({d, m, k});
        }
    std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.d < b.d; });
    for (const Pair& p : pairs)
      if (!out[static_cast<size_t>(p.m)].found && !used[p.k]) take(p.m, p.k);
  }
  // By participation: the upper-branch exponent identified with the mode.
  for (int m = 0; m < n; ++m) {
    if (out[static_cast<size_t>(m)].found) continue;
    size_t best = all.size();
    double bp = -1.0;
    for (size_t k = 0; k < all.size(); ++k)
      if (!used[k] && candidate(k) && all[k].mode == m && all[k].participation[static_cast<size_t>(m)] > bp)
        best = k, bp = all[k].participation[static_cast<size_t>(m)];
    if (best < all.size()) take(m, best);
  }
  // Anything left: the unused exponent with the largest participation of the mode.
  for (int m = 0; m < n; ++m) {
    if (out[static_cast<size_t>(m)].found) continue;
    size_t best = all.size();
    double bp = -1.0;
    for (size_t k = 0; k < all.size(); ++k)
      if (!used[k] && candidate(k) && all[k].participation[static_cast<size_t>(m)] > bp)
        best = k, bp = all[k].participation[static_cast<size_t>(m)];
    if (best < all.size()) take(m, best);
  }
  return out;
}

namespace {
// The exponents of the transition matrix, one per conjugate pair (and every real
// multiplier), each with its frequency resolved against its partner among the
// eigenvalues of the averaged system A0 = mean A(psi) (exact in hover, the
// first approximation in forward flight: it carries the aerodynamic damping's
// shift of the frequency that the vacuum frequencies do not), and its modal
// participation with the velocities weighted by 1/|eta| at the resolved frequency.
std::vector<IdentifiedExponent> identify_with_averaged_system(const std::vector<CharacteristicExponent>& exps,
                                                              const Eigen::MatrixXd& A0, int n) {
  Eigen::EigenSolver<Eigen::MatrixXd> es(A0);
  std::vector<std::complex<double>> est;
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i)
    if (es.eigenvalues()[i].imag() >= -1e-12) est.push_back(es.eigenvalues()[i]);
  std::vector<IdentifiedExponent> out;
  for (const CharacteristicExponent& c : exps) {
    const double re = c.exponent.real(), im = c.exponent.imag();
    const bool real_multiplier = std::abs(c.multiplier.imag()) <= 1e-12 * std::abs(c.multiplier);
    if (!real_multiplier && im < 0.0) continue;  // the conjugate of one kept
    double best = std::numeric_limits<double>::max(), freq = std::abs(im);
    for (const auto& s : est)
      for (double sign : {1.0, -1.0}) {
        const double f = resolve_frequency(sign * im, s.imag());
        const double d = std::abs(re - s.real()) + std::abs(f - s.imag());
        if (d < best) best = d, freq = f;
      }
    IdentifiedExponent id;
    id.exponent = c;
    id.frequency = freq;
    id.damping = re;
    id.participation = modal_participation(c.eigenvector, n, std::hypot(re, freq));
    id.mode = static_cast<int>(std::max_element(id.participation.begin(), id.participation.end()) -
                               id.participation.begin());
    out.push_back(std::move(id));
  }
  return out;
}
}  // namespace

StabilityResult floquet_stability(const BladeEquations& eq, const FlightState& f, const PeriodicResponse& r,
                                  double rtol) {
  const std::vector<Eigen::MatrixXd> A = state_matrices(eq, f, r);
  const PeriodicInterpolant interp(A);
  TransitionOptions o;
  o.relative_tolerance = rtol;
  o.absolute_tolerance = 1e-2 * rtol;
  const TransitionMatrix T = transition_matrix([&interp](double psi, Eigen::MatrixXd& M) { interp.evaluate(psi, M); },
                                               eq.state_size(), o);
  Eigen::MatrixXd A0 = Eigen::MatrixXd::Zero(A.front().rows(), A.front().cols());
  for (const auto& a : A) A0 += a / static_cast<double>(A.size());
  StabilityResult s;
  s.steps = T.steps;
  s.all = identify_with_averaged_system(characteristic_exponents(T.phi), A0, eq.size());
  s.modes = mode_exponents(s.all, eq.mode_labels());
  return s;
}

}  // namespace imra::solve
