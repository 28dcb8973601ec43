// Tick and limit arithmetic. Tick values are built as integer multiples of an
// exact decimal step so labels never show float noise.
#include "plot/ticks.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace imra::plot {
namespace {

double pow10i(int e) {
  double r = 1;
  for (int i = 0; i < std::abs(e); ++i) r *= 10;
  return e < 0 ? 1 / r : r;
}

// k * mantissa * 10^exponent, dividing by an exact power of ten for negative exponents.
double multiple(long long k, const NiceStep& s) {
  const double m = static_cast<double>(k) * s.mantissa;
  return s.exponent < 0 ? m / pow10i(-s.exponent) : m * pow10i(s.exponent);
}

int decimals_for(const NiceStep& s, int shift = 0) {
  const int e = s.exponent - shift;
  return std::max(0, -e) + (s.mantissa == 2.5 && e <= 0 ? 1 : 0);
}

const char* kMinus = "\xE2\x88\x92";  // U+2212

}  // namespace

double NiceStep::value() const { return multiple(1, *this); }

NiceStep nice_step(double span, int target) {
  target = std::max(1, target);
  const double raw = span / target;
  const int e = static_cast<int>(std::floor(std::log10(raw)));
  NiceStep best{1, e};
  double best_err = 1e300;
  for (int de = -1; de <= 1; ++de)
    for (double m : {1.0, 2.0, 2.5, 5.0}) {
      const NiceStep s{m, e + de};
      const double n = span / s.value();
      const double err = std::abs(std::log(n / target)) + (m == 2.5 ? 0.25 : 0.0);  // 2.5 only when clearly better
      if (err < best_err) {
        best_err = err;
        best = s;
      }
    }
  return best;
}

std::pair<double, double> nice_limits(double lo, double hi, bool pad, int target) {
  if (!(hi > lo)) {  // single value: open a symmetric window around it
    const double d = lo == 0 ? 1.0 : std::abs(lo) * 0.1;
    lo -= d;
    hi += d;
  }
  const double span = hi - lo;
  const NiceStep step = nice_step(span, target);
  const double sv = step.value(), tol = 1e-9 * span;
  // Tick multiples built from the exact decimal step, so limits carry no float noise either.
  auto snap_down = [&](double v) { return multiple(static_cast<long long>(std::floor((v + tol) / sv)), step); };
  auto snap_up = [&](double v) { return multiple(static_cast<long long>(std::ceil((v - tol) / sv)), step); };
  if (pad) {
    // Margin of 4 % outside the data; round out to a tick when that costs at most 15 %, else 5 %.
    const double sa = snap_down(lo - 0.04 * span), sb = snap_up(hi + 0.04 * span);
    return {lo - sa <= 0.15 * span ? sa : lo - 0.05 * span, sb - hi <= 0.15 * span ? sb : hi + 0.05 * span};
  }
  // Independent axis: tight, unless a tick lies within 5 % outside.
  const double sa = snap_down(lo), sb = snap_up(hi);
  return {lo - sa <= 0.05 * span ? sa : lo, sb - hi <= 0.05 * span ? sb : hi};
}

std::pair<double, double> log_limits(double lo, double hi) {
  int d0 = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
  int d1 = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
  if (d1 <= d0) d1 = d0 + 1;
  return {pow10i(d0), pow10i(d1)};
}

std::string format_tick(double value, int decimals) {
  std::string s = fmt::format("{:.{}f}", value, decimals);
  // "-0.00" is zero.
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  if (!s.empty() && s[0] == '-') s = kMinus + s.substr(1);
  return s;
}

AxisTicks linear_ticks(double lo, double hi, int target) {
  AxisTicks t;
  const NiceStep step = nice_step(hi - lo, target);
  const double sv = step.value();
  const double tol = 1e-9 * (hi - lo);
  const auto k0 = static_cast<long long>(std::ceil((lo - tol) / sv));
  const auto k1 = static_cast<long long>(std::floor((hi + tol) / sv));
  double biggest = 0;
  for (long long k = k0; k <= k1; ++k) {
    t.major.push_back(multiple(k, step));
    biggest = std::max(biggest, std::abs(t.major.back()));
  }
  // Very large or small numbers: print mantissas and one "x10^n" multiplier.
  int shift = 0;
  if (biggest >= 1e5 || (biggest > 0 && biggest < 1e-3)) shift = static_cast<int>(std::floor(std::log10(biggest)));
  for (long long k = k0; k <= k1; ++k) {
    const NiceStep shifted{step.mantissa, step.exponent - shift};
    t.labels.push_back(format_tick(multiple(k, shifted), decimals_for(step, shift)));
  }
  if (shift != 0) t.multiplier = "\\times10^{" + format_tick(shift, 0) + "}";
  // Minor ticks: 5 per interval (4 for a mantissa of 2).
  const int nminor = step.mantissa == 2 ? 4 : 5;
  const NiceStep mstep{step.mantissa / nminor, step.exponent};
  const auto m0 = static_cast<long long>(std::ceil((lo - tol) / mstep.value()));
  const auto m1 = static_cast<long long>(std::floor((hi + tol) / mstep.value()));
  for (long long m = m0; m <= m1; ++m)
    if (m % nminor != 0) t.minor.push_back(multiple(m, mstep));
  return t;
}

AxisTicks log_ticks(double lo, double hi) {
  AxisTicks t;
  const int d0 = static_cast<int>(std::ceil(std::log10(lo) - 1e-9));
  const int d1 = static_cast<int>(std::floor(std::log10(hi) + 1e-9));
  const int decades = d1 - d0 + 1;
  const int every = std::max(1, (decades + 7) / 8);  // at most about 8 labels
  for (int d = d0; d <= d1; ++d) {
    t.major.push_back(pow10i(d));
    t.labels.push_back((d - d0) % every == 0 ? "10^{" + format_tick(d, 0) + "}" : "");
  }
  if (decades <= 10) {
    const int e0 = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
    for (int d = e0; d <= d1; ++d)
      for (int m = 2; m <= 9; ++m) {
        const double v = m * pow10i(d);
        if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) t.minor.push_back(v);
      }
  }
  // Less than one decade visible: label the minor positions too so the axis is readable.
  if (t.major.size() < 2) {
    for (double v : t.minor) {
      t.major.push_back(v);
      t.labels.push_back(format_tick(v, std::max(0, -static_cast<int>(std::floor(std::log10(v) + 1e-9)))));
    }
    t.minor.clear();
    std::vector<std::pair<double, std::string>> both;
    for (std::size_t i = 0; i < t.major.size(); ++i) both.emplace_back(t.major[i], t.labels[i]);
    std::sort(both.begin(), both.end());
    t.major.clear();
    t.labels.clear();
    for (auto& [v, s] : both) {
      t.major.push_back(v);
      t.labels.push_back(s);
    }
  }
  return t;
}

AxisTicks explicit_ticks(const std::vector<double>& values, double lo, double hi, bool log) {
  AxisTicks t;
  const double tol = 1e-9 * (hi - lo);
  for (double v : values)
    if (v >= lo - tol && v <= hi + tol) t.major.push_back(v);
  std::sort(t.major.begin(), t.major.end());
  // Fewest decimals (up to 10) that print every value back exactly enough.
  int decimals = 0;
  for (; decimals < 10; ++decimals) {
    bool ok = true;
    for (double v : t.major) {
      const double scale = pow10i(decimals);
      if (std::abs(std::round(v * scale) / scale - v) > 1e-9 * std::max(1.0, std::abs(v))) ok = false;
    }
    if (ok) break;
  }
  for (double v : t.major) {
    const double e = log ? std::log10(v) : 0;
    if (log && std::abs(e - std::round(e)) < 1e-9)
      t.labels.push_back("10^{" + format_tick(std::round(e), 0) + "}");
    else
      t.labels.push_back(format_tick(v, decimals));
  }
  return t;
}

}  // namespace imra::plot
