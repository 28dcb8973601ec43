#include "fem/gauss_quadrature.hpp"

#include <array>
#include <cmath>
#include <mutex>
#include <numbers>
#include <stdexcept>

namespace imra::fem {

namespace {
// Roots of the Legendre polynomial P_n by Newton's method from Chebyshev-like
// starting values; weights 2 / ((1 - x^2) P_n'(x)^2), mapped to [0, 1].
QuadratureRule make_rule(int n) {
  QuadratureRule r;
  for (int i = 0; i < n; ++i) {
    double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double dp = 0.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      double pn = n == 1 ? x : p1;
      double pm = n == 1 ? 1.0 : p0;
      dp = n * (x * pn - pm) / (x * x - 1.0);
      double dx = pn / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    // recompute derivative at converged root
    double p0 = 1.0, p1 = x;
    for (int k = 2; k <= n; ++k) {
      double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
      p0 = p1;
      p1 = p2;
    }
    dp = n == 1 ? 1.0 : n * (x * p1 - p0) / (x * x - 1.0);
    double w = 2.0 / ((1.0 - x * x) * dp * dp);
    r.points.push_back(0.5 * (1.0 - x));
    r.weights.push_back(0.5 * w);
  }
  return r;
}
}  // namespace

const QuadratureRule& gauss_legendre(int n) {
  if (n < 1 || n > 16) throw std::invalid_argument("gauss_legendre: 1 <= n <= 16");
  static std::array<QuadratureRule, 17> cache;
  static std::once_flag flags[17];
  std::call_once(flags[n], [n] { cache[static_cast<size_t>(n)] = make_rule(n); });
  return cache[static_cast<size_t>(n)];
}

}  // namespace imra::fem
