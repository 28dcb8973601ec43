#pragma once
// C81-format airfoil tables: cl, cd and cm against angle of attack and Mach number, read
// strictly (fixed columns, compiler-form diagnostics) and interpolated bilinearly, for doubles
// and for ceres::Jet (the derivative is that of the interpolation segment chosen from the
// scalar part). (doc/theory/airfoil-tables.md)
#include <ceres/jet.h>

#include "ad/scalar_part.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace imra::aero {

// Every reading error: "FILE:LINE:COL: error: <what> (expected <...>, found '<text>')".
class AirfoilTableError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct AirfoilCoefficients {
  double cl, cd, cm;
};
template <typename T>
struct AirfoilCoefficientsT {
  T cl, cd, cm;
  // The double twin converts to AirfoilCoefficients.
  operator AirfoilCoefficients() const requires std::is_same_v<T, double> { return {cl, cd, cm}; }
};

class AirfoilTable {
 public:
  // One coefficient (lift, drag or moment block) on its own grid.
  struct Block {
    std::vector<double> mach;       // strictly increasing, in [0, 1.5)
    std::vector<double> alpha_deg;  // strictly increasing, in [-180, 180]
    std::vector<double> alpha_rad;  // alpha_deg * pi / 180
    std::vector<double> values;     // row-major: values[i * mach.size() + j] at (alpha_i, mach_j)
    double at(std::size_t i, std::size_t j) const { return values[i * mach.size() + j]; }
  };

  static AirfoilTable read_c81(const std::string& path);  // throws AirfoilTableError
  static AirfoilTable parse_c81(const std::string& text, const std::string& name_for_messages);

  const std::string& title() const { return title_; }
  const Block& lift() const { return lift_; }
  const Block& drag() const { return drag_; }
  const Block& moment() const { return moment_; }

  // alpha in radians (any real: wrapped into [-pi, pi) if the table spans -180..180 deg,
  // otherwise clamped to each block's range), mach >= 0 (clamped to each block's Mach range).
  // Bilinear interpolation; T is double or ceres::Jet<double, N>. The segment is chosen from
  // the scalar part only: [x_i, x_i+1) with x_i <= x < x_i+1 (the upper segment at an interior
  // node), the last segment at the upper end; a clamped variable carries zero derivative.
  // A non-finite alpha or mach gives NaN coefficients. The double result converts to
  // AirfoilCoefficients.
  template <typename T>
  AirfoilCoefficientsT<T> coefficients(const T& alpha, const T& mach) const;

  bool covers_full_circle() const { return full_circle_; }
  // The most Mach numbers of the three blocks (1: the table does not depend on Mach).
  std::size_t mach_count() const {
    return std::max({lift_.mach.size(), drag_.mach.size(), moment_.mach.size()});
  }  // alpha spans [-180, 180] deg in all three blocks

 private:
  template <typename T>
  static T interpolate(const Block& b, const T& alpha, const T& mach, bool periodic);
  // Index i of the segment [grid[i], grid[i+1]] for x (clamped to [0, n-2]); n >= 2.
  static std::size_t segment(const std::vector<double>& grid, double x) {
    const auto it = std::upper_bound(grid.begin(), grid.end(), x);
    const std::ptrdiff_t i = (it - grid.begin()) - 1;
    return static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(i, 0, static_cast<std::ptrdiff_t>(grid.size()) - 2));
  }

  std::string title_;
  Block lift_, drag_, moment_;
  bool full_circle_ = false;
};

template <typename T>
T AirfoilTable::interpolate(const Block& b, const T& alpha, const T& mach, bool periodic) {
  // Angle: periodic (already wrapped by the caller; rounding may leave it a hair outside the
  // grid, which the end segment extends linearly) or clamped.
  const std::vector<double>& ag = b.alpha_rad;
  const double a = ad::scalar_part(alpha);
  T t;
  std::size_t i;
  if (!periodic && a < ag.front()) {
    i = 0;
    t = T(0.0);
  } else if (!periodic && a > ag.back()) {
    i = ag.size() - 2;
    t = T(1.0);
  } else {
    i = segment(ag, a);
    t = (alpha - ag[i]) / (ag[i + 1] - ag[i]);
  }
  // Convex combinations (1 - t) f_i + t f_i+1: exact node values at t = 0 and t = 1.
  const T one_t = 1.0 - t;
  // Mach: clamped; a single Mach number means no Mach dependence.
  const std::vector<double>& mg = b.mach;
  if (mg.size() == 1) return one_t * b.at(i, 0) + t * b.at(i + 1, 0);
  const double m = ad::scalar_part(mach);
  T s;
  std::size_t j;
  if (m < mg.front()) {
    j = 0;
    s = T(0.0);
  } else if (m > mg.back()) {
    j = mg.size() - 2;
    s = T(1.0);
  } else {
    j = segment(mg, m);
    s = (mach - mg[j]) / (mg[j + 1] - mg[j]);
  }
  const T c0 = one_t * b.at(i, j) + t * b.at(i + 1, j);
  const T c1 = one_t * b.at(i, j + 1) + t * b.at(i + 1, j + 1);
  return (1.0 - s) * c0 + s * c1;
}

template <typename T>
AirfoilCoefficientsT<T> AirfoilTable::coefficients(const T& alpha, const T& mach) const {
  const double a = ad::scalar_part(alpha);
  if (!std::isfinite(a) || !std::isfinite(ad::scalar_part(mach))) {
    const T nan(std::numeric_limits<double>::quiet_NaN());
    return {nan, nan, nan};
  }
  T aw = alpha;
  if (full_circle_) {
    constexpr double two_pi = 2.0 * std::numbers::pi;
    const double k = std::floor((a + std::numbers::pi) / two_pi);
    if (k != 0.0) aw = alpha - k * two_pi;
  }
  return {interpolate(lift_, aw, mach, full_circle_), interpolate(drag_, aw, mach, full_circle_),
          interpolate(moment_, aw, mach, full_circle_)};
}

}  // namespace imra::aero
