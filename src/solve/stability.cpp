#include "solve/stability.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include "solve/constant_coefficient.hpp"
#include "solve/fourier.hpp"
#include "solve/quasilinearization.hpp"

namespace imra::solve {

namespace {
// The other member of a complex pair (the conjugate multiplier), or all.size().
size_t conjugate_member(const std::vector<IdentifiedExponent>& all, size_t k) {
  const std::complex<double> target = std::conj(all[k].exponent.multiplier);
  size_t best = all.size();
  double bd = 1e-9 * std::abs(target);
  for (size_t j = 0; j < all.size(); ++j) {
    const double d = std::abs(all[j].exponent.multiplier - target);
    if (j != k && d <= bd) best = j, bd = d;
  }
  return best;
}
}  // namespace

std::vector<ModeExponent> mode_exponents(std::vector<IdentifiedExponent>& all, const std::vector<std::string>& labels,
                                         const std::vector<ModeExponent>* previous) {
  const int n = static_cast<int>(labels.size());
  std::vector<ModeExponent> out(static_cast<size_t>(n));
  std::vector<bool> used(all.size(), false);
  // The frequencies of the harmonic content (identify_all_exponents), before a continued row moves
  // its exponent to the branch nearest its previous frequency.
  std::vector<double> harmonic_frequency;
  for (const auto& e : all) harmonic_frequency.push_back(e.frequency);
  // A row takes the upper member of a complex pair (frequency >= 0) or a real exponent.
  auto candidate = [&](size_t k) {
    return is_real_multiplier(all[k].exponent) || all[k].frequency >= 0.0;
  };
  for (int m = 0; m < n; ++m) out[static_cast<size_t>(m)].mode = labels[static_cast<size_t>(m)];
  auto take = [&](int m, size_t k, bool continued) {
    const IdentifiedExponent& e = all[k];
    ModeExponent& r = out[static_cast<size_t>(m)];
    r.real = e.damping;
    r.imag = e.exponent.exponent.imag();
    r.frequency = e.frequency;
    const double mag = std::hypot(e.damping, e.frequency);
    r.damping_ratio = mag > 0 ? -e.damping / mag : 0.0;
    r.participation = e.participation.empty() ? 0.0 : e.participation[static_cast<size_t>(m)];
    r.found = true;
    r.index = static_cast<int>(k);
    r.real_pair = is_real_multiplier(e.exponent);
    r.continued = continued;
    used[k] = true;
  };
  if (previous && static_cast<int>(previous->size()) == n) {
    // Continuation: nearest exponent to the previous point's, greedy in order of distance, each
    // on the branch (Im eta + k, a real multiplier's k/2) nearest the previous frequency, so that a
    // sweep's rows stay on their branches where the dominant harmonic changes (doc/theory/floquet.md).
    struct Pair { double d; int m; size_t k; double f; };
    std::vector<Pair> pairs;
    for (int m = 0; m < n; ++m) {
      const ModeExponent& prev = (*previous)[static_cast<size_t>(m)];
      if (!prev.found) continue;
      for (size_t k = 0; k < all.size(); ++k) {
        const CharacteristicExponent& c = all[k].exponent;
        const bool real = is_real_multiplier(c);
        const double f = real ? locked_frequency(c, prev.frequency) : resolve_frequency(c.exponent.imag(), prev.frequency);
        if (!real && f < 0.0) continue;  // a row holds the upper member
        pairs.push_back({std::hypot(all[k].damping - prev.real, f - prev.frequency), m, k, f});
      }
    }
    std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.d < b.d; });
    for (const Pair& p : pairs) {
      if (out[static_cast<size_t>(p.m)].found || used[p.k]) continue;
      if (!is_real_multiplier(all[p.k].exponent)) {
        const size_t partner = conjugate_member(all, p.k);
        if (partner < all.size()) {
          if (used[partner]) continue;
          all[partner].frequency = -p.f;
          used[partner] = true;
        }
      }
      all[p.k].frequency = p.f;
      take(p.m, p.k, true);
    }
  }
  // By participation: the candidate identified with the mode.
  for (int m = 0; m < n; ++m) {
    if (out[static_cast<size_t>(m)].found) continue;
    size_t best = all.size();
    double bp = -1.0;
    for (size_t k = 0; k < all.size(); ++k)
      if (!used[k] && candidate(k) && all[k].mode == m && all[k].participation[static_cast<size_t>(m)] > bp)
        best = k, bp = all[k].participation[static_cast<size_t>(m)];
    if (best < all.size()) take(m, best, false);
  }
  // Anything left: the unused candidate with the largest participation of the mode.
  for (int m = 0; m < n; ++m) {
    if (out[static_cast<size_t>(m)].found) continue;
    size_t best = all.size();
    double bp = -1.0;
    for (size_t k = 0; k < all.size(); ++k)
      if (!used[k] && candidate(k) && all[k].participation[static_cast<size_t>(m)] > bp)
        best = k, bp = all[k].participation[static_cast<size_t>(m)];
    if (best < all.size()) take(m, best, false);
  }
  // A real exponent's partner: the unused real exponent of the same multiplier sign and
  // frequency with the largest share of the row's mode; the row shows the upper member.
  for (int m = 0; m < n; ++m) {
    ModeExponent& r = out[static_cast<size_t>(m)];
    if (!r.found || !r.real_pair) continue;
    const IdentifiedExponent& e = all[static_cast<size_t>(r.index)];
    size_t best = all.size();
    double bp = -1.0;
    for (size_t k = 0; k < all.size(); ++k)
      if (!used[k] && is_real_multiplier(all[k].exponent) &&
          (all[k].exponent.multiplier.real() < 0) == (e.exponent.multiplier.real() < 0) &&
          std::abs(harmonic_frequency[k] - harmonic_frequency[static_cast<size_t>(r.index)]) < 1e-9 &&
          all[k].participation[static_cast<size_t>(m)] > bp)
        best = k, bp = all[k].participation[static_cast<size_t>(m)];
    if (best == all.size()) continue;
    used[best] = true;
    all[best].frequency = e.frequency;  // both members locked at the row's k/2
    if (all[best].damping > e.damping) {
      const int lower = r.index;
      const bool continued = r.continued;
      take(m, best, continued);
      r.lower_index = lower;
    } else {
      r.lower_index = static_cast<int>(best);
    }
    r.lower_real = all[static_cast<size_t>(r.lower_index)].damping;
  }
  // Labels: the row's mode where its exponent is mostly that mode, or where the row
  // continues a labelled row of the previous point; otherwise "mixed".
  for (int m = 0; m < n; ++m) {
    ModeExponent& r = out[static_cast<size_t>(m)];
    if (!r.found) continue;
    const ExponentLabel l = label_exponent(all[static_cast<size_t>(r.index)].participation, labels, m);
    const bool prev_labelled = r.continued && previous && (*previous)[static_cast<size_t>(m)].label == r.mode;
    r.label = l.supported || prev_labelled ? r.mode : l.text;
  }
  return out;
}

StabilityResult floquet_stability(const BladeEquations& eq, const FlightState& f, const PeriodicResponse& r,
                                  const StabilityOptions& o) {
  StabilityResult s;
  s.labels = eq.exponent_labels();  // the modes, then the inflow states
  if (o.route == StabilityRoute::Automatic) {
    // doc/theory/constant-coefficient-exponents.md: time invariant, so eta = eig(A).
    s.route_note = axisymmetry_violation(f);
    if (s.route_note.empty()) {
      const ConstantSystem c = constant_state_matrix(eq, f, r, kCheckAzimuths, o.parallel);
      if (c.constant) {
        s.route = "eigenvalues of the constant A (axisymmetric condition)";
        s.all = identify_all_exponents(constant_system_exponents(c.A), {}, eq.mode_frequencies());
        s.modes = mode_exponents(s.all, s.labels);
        return s;
      }
      s.route_note = c.reason;
    }
    s.route_note = "not axisymmetric: " + s.route_note;
  }
  const std::vector<Eigen::MatrixXd> A = state_matrices(eq, f, r, o.parallel);
  const PeriodicInterpolant interp(A);
  TransitionOptions to;
  to.relative_tolerance = o.relative_tolerance;
  to.absolute_tolerance = 1e-2 * o.relative_tolerance;
  to.threads = o.parallel ? o.parallel->threads() : 2;
  to.magnus = o.magnus;
  to.samples = static_cast<int>(A.size());  // the Floquet modes' harmonic content (solve/floquet_modes.hpp)
  const TransitionMatrix T = transition_matrix([&interp](double psi, Eigen::MatrixXd& M) { interp.evaluate(psi, M); },
                                               eq.state_size(), to);
  s.steps = T.steps;
  s.magnus = o.magnus;
  s.all = identify_all_exponents(characteristic_exponents(T.phi), T.samples, eq.mode_frequencies());
  s.modes = mode_exponents(s.all, s.labels);
  return s;
}

StabilityResult floquet_stability(const BladeEquations& eq, const FlightState& f, const PeriodicResponse& r,
                                  double rtol) {
  StabilityOptions o;
  o.relative_tolerance = rtol;
  return floquet_stability(eq, f, r, o);
}

}  // namespace imra::solve
