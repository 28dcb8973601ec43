#include "solve/exponent_labels.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <fmt/format.h>

#include "solve/floquet_modes.hpp"

namespace imra::solve {

bool is_real_multiplier(const CharacteristicExponent& c) {
  return std::abs(c.multiplier.imag()) <= 1e-12 * std::abs(c.multiplier);
}

double locked_frequency(const CharacteristicExponent& c, double estimate) {
  const double base = c.multiplier.real() < 0.0 ? 0.5 : 0.0;
  const double k = std::max(0.0, std::round(estimate - base));
  return base + k;
}

std::vector<IdentifiedExponent> identify_all_exponents(const std::vector<CharacteristicExponent>& exps,
                                                       const std::vector<Eigen::MatrixXd>& samples,
                                                       const std::vector<double>& vacuum) {
  const int n = static_cast<int>(vacuum.size());
  std::vector<IdentifiedExponent> out;
  for (const CharacteristicExponent& c : exps) {
    const int extra = static_cast<int>(c.eigenvector.size()) - 2 * n;
    const FloquetModeContent m = floquet_mode_content(c, samples, vacuum, extra);
    IdentifiedExponent id;
    id.exponent = c;
    id.damping = c.exponent.real();
    id.frequency = m.frequency;
    id.participation = m.participation;
    id.mode = m.mode;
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
