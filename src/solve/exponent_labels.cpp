#include "solve/exponent_labels.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <fmt/format.h>

namespace imra::solve {

bool is_real_multiplier(const CharacteristicExponent& c) {
  return std::abs(c.multiplier.imag()) <= 1e-12 * std::abs(c.multiplier);
}

double locked_frequency(const CharacteristicExponent& c, double estimate) {
  const double base = c.multiplier.real() < 0.0 ? 0.5 : 0.0;
  const double k = std::max(0.0, std::round(estimate - base));
  return base + k;
}

namespace {
int dominant(const std::vector<double>& p) {
  return static_cast<int>(std::max_element(p.begin(), p.end()) - p.begin());
}
}  // namespace

std::vector<IdentifiedExponent> identify_all_exponents(const std::vector<CharacteristicExponent>& exps,
                                                       const Eigen::MatrixXd& A0, const std::vector<double>& vacuum) {
  // n modes (the vacuum frequencies) and the extra first-order states (inflow states) of A0;
  // an extra state's estimate starts at frequency 0.
  const int n = static_cast<int>(vacuum.size()), extra = static_cast<int>(A0.rows()) - 2 * n;
  Eigen::EigenSolver<Eigen::MatrixXd> es(A0);
  // The averaged system's eigenvalues (upper half plane), and each mode's A0 frequency:
  // that of the eigenvalue it dominates most.
  std::vector<std::complex<double>> est;
  std::vector<bool> est_of_mode;  // the A0 eigenvalue is dominated by a mode (not an extra state)
  std::vector<double> mode_estimate(vacuum.begin(), vacuum.end());
  mode_estimate.resize(static_cast<size_t>(n + extra), 0.0);
  std::vector<double> best_share(static_cast<size_t>(n + extra), -1.0);
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) {
    const std::complex<double> s = es.eigenvalues()[i];
    if (s.imag() < -1e-12) continue;
    est.push_back(s);
    const std::vector<double> p = modal_participation(es.eigenvectors().col(i), n, std::abs(s), extra);
    const int m = dominant(p);
    est_of_mode.push_back(m < n);
    if (p[static_cast<size_t>(m)] > best_share[static_cast<size_t>(m)])
      best_share[static_cast<size_t>(m)] = p[static_cast<size_t>(m)], mode_estimate[static_cast<size_t>(m)] = s.imag();
  }
  double top = 0.0;
  for (double w : mode_estimate) top = std::max(top, std::abs(w));

  std::vector<IdentifiedExponent> out;
  for (const CharacteristicExponent& c : exps) {
    const double re = c.exponent.real(), im = c.exponent.imag();
    IdentifiedExponent id;
    id.exponent = c;
    id.damping = re;
    if (is_real_multiplier(c)) {
      // Locked: the candidate k/2 whose dominant mode's A0 frequency is nearest.
      double best = std::numeric_limits<double>::max(), freq = locked_frequency(c, 0.0);
      for (double f = locked_frequency(c, 0.0); f <= top + 1.0; f += 1.0) {
        const std::vector<double> p = modal_participation(c.eigenvector, n, std::hypot(re, f), extra);
        const double d = std::abs(f - mode_estimate[static_cast<size_t>(dominant(p))]);
        if (d < best) best = d, freq = f;
      }
      id.frequency = freq;
    } else if (extra > 0) {
      // With extra states the average A0 decouples the fixed-frame inflow states (their coupling
      // goes as cos psi, sin psi), so its eigenvalues are poor estimates of the coupled exponents'
      // damping (doc/theory/dynamic-inflow.md, "Exponents and labels"): the A0 frequency nearest its
      // own by frequency alone among the modes' A0 eigenvalues, on either branch; but an exponent that is
      // then dominated by an inflow
      // state takes that state's A0 frequency.
      double best = std::numeric_limits<double>::max(), freq = im;
      for (size_t k = 0; k < est.size(); ++k) {
        if (!est_of_mode[k]) continue;  // the modes' A0 frequencies only
        for (double sign : {1.0, -1.0}) {
          const double f = resolve_frequency(im, sign * est[k].imag());
          const double d = std::abs(sign * f - est[k].imag());
          if (d < best) best = d, freq = f;
        }
      }
      const int m = dominant(modal_participation(c.eigenvector, n, std::hypot(re, freq), extra));
      if (m >= n) {
        const double w = mode_estimate[static_cast<size_t>(m)];
        const double a = resolve_frequency(im, w), b = resolve_frequency(im, -w);
        freq = std::abs(a - w) <= std::abs(b + w) ? a : b;
      }
      id.frequency = freq;
    } else {
      // Against the nearest A0 eigenvalue s, on either branch: Im(eta) + k near +Im s (this
      // member is the upper one) or near -Im s (it is the conjugate); the two members
      // of a pair come out with opposite signs.
      double best = std::numeric_limits<double>::max(), freq = im;
      for (const auto& s : est)
        for (double sign : {1.0, -1.0}) {
          const double f = resolve_frequency(im, sign * s.imag());
          const double d = std::abs(re - s.real()) + std::abs(sign * f - s.imag());
          if (d < best) best = d, freq = f;
        }
      id.frequency = freq;
    }
    id.participation = modal_participation(c.eigenvector, n, std::hypot(re, id.frequency), extra);
    id.mode = dominant(id.participation);
    out.push_back(std::move(id));
  }
  return out;
}

ExponentLabel label_exponent(const std::vector<double>& p, const std::vector<std::string>& labels, int row) {
  ExponentLabel l;
  std::vector<size_t> order(p.size());
  for (size_t i = 0; i < p.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return p[a] > p[b]; });
  if (order.empty()) return l;
  l.first = labels[order[0]];
  l.first_share = p[order[0]];
  // The second name: the row's own mode when another one leads, else the runner-up.
  size_t second = order.size() > 1 ? order[1] : order[0];
  if (row >= 0 && static_cast<size_t>(row) != order[0]) second = static_cast<size_t>(row);
  if (order.size() > 1) l.second = labels[second], l.second_share = p[second];
  l.supported = l.first_share >= kLabelShare && (row < 0 || static_cast<size_t>(row) == order[0]);
  if (l.supported) {
    l.text = l.first;
  } else {
    l.text = fmt::format("mixed {} {:.0f}% / {} {:.0f}%", l.first.c_str(), 100 * l.first_share, l.second.c_str(),
                  100 * l.second_share);
  }
  return l;
}

}  // namespace imra::solve
