// "Nice" axis limits and tick positions (1, 2, 2.5, 5 x 10^n; log decades) and
// tick labels printed without floating-point noise.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace imra::plot {

// A step of mantissa x 10^exponent with mantissa in {1, 2, 2.5, 5}.
struct NiceStep {
  double mantissa = 1;
  int exponent = 0;
  double value() const;
};

// Step giving about `target` intervals over `span` (> 0).
NiceStep nice_step(double span, int target);

// Automatic limits for data in [lo, hi]. pad = leave a margin (value axes);
// otherwise limits are tight unless a tick lies very close outside.
std::pair<double, double> nice_limits(double lo, double hi, bool pad, int target);

// Automatic limits of a log axis: whole decades around [lo, hi] (both > 0).
std::pair<double, double> log_limits(double lo, double hi);

struct AxisTicks {
  std::vector<double> major, minor;  // data values inside the limits
  std::vector<std::string> labels;   // one per major tick, markup; may be "" (unlabelled)
  std::string multiplier;            // e.g. "\times10^{-3}" when labels are scaled, else ""
};

AxisTicks linear_ticks(double lo, double hi, int target);
AxisTicks log_ticks(double lo, double hi);
AxisTicks explicit_ticks(const std::vector<double>& values, double lo, double hi, bool log);

// Decimal text of k * step with just the digits the step needs; "-" is a true minus sign.
std::string format_tick(double value, int decimals);

}  // namespace imra::plot
