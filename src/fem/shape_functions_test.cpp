#include "fem/shape_functions.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "fem/gauss_quadrature.hpp"

namespace imra::fem {

// Hermite cubics interpolate nodal values and slopes: H(0) = (1,0,0,0), H'(0) = (0,1,0,0), ...
TEST(ShapeFunctions, HermiteNodalConditions) {
  const double l = 0.37;
  auto a = hermite_cubic(0.0, l), b = hermite_cubic(1.0, l);
  std::array<double, 4> h0{1, 0, 0, 0}, d0{0, 1, 0, 0}, h1{0, 0, 1, 0}, d1{0, 0, 0, 1};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(a.h[i], h0[i], 1e-15);
    EXPECT_NEAR(a.dh[i], d0[i], 1e-14);
    EXPECT_NEAR(b.h[i], h1[i], 1e-15);
    EXPECT_NEAR(b.dh[i], d1[i], 1e-14);
  }
}

// A cubic is reproduced exactly, with its first and second derivatives.
TEST(ShapeFunctions, HermiteReproducesCubic) {
  const double x0 = 0.2, l = 0.5;
  auto f = [](double x) { return 1 - 2 * x + 3 * x * x - 4 * x * x * x; };
  auto df = [](double x) { return -2 + 6 * x - 12 * x * x; };
  auto d2f = [](double x) { return 6 - 24 * x; };
  const double q[4] = {f(x0), df(x0), f(x0 + l), df(x0 + l)};
  for (double s : {0.1, 0.33, 0.8}) {
    auto H = hermite_cubic(s, l);
    double v = 0, dv = 0, d2v = 0;
    for (int i = 0; i < 4; ++i) v += H.h[i] * q[i], dv += H.dh[i] * q[i], d2v += H.d2h[i] * q[i];
    const double x = x0 + s * l;
    EXPECT_NEAR(v, f(x), 1e-13);
    EXPECT_NEAR(dv, df(x), 1e-12);
    EXPECT_NEAR(d2v, d2f(x), 1e-11);
  }
}

TEST(ShapeFunctions, QuadraticLagrangeReproducesQuadratic) {
  const double x0 = 0.3, l = 0.25;
  auto f = [](double x) { return 2 - x + 5 * x * x; };
  const double q[3] = {f(x0), f(x0 + 0.5 * l), f(x0 + l)};
  for (double s : {0.0, 0.2, 0.5, 0.9, 1.0}) {
    auto N = lagrange_quadratic(s, l);
    double v = 0, dv = 0;
    for (int i = 0; i < 3; ++i) v += N.n[i] * q[i], dv += N.dn[i] * q[i];
    const double x = x0 + s * l;
    EXPECT_NEAR(v, f(x), 1e-14);
    EXPECT_NEAR(dv, -1 + 10 * x, 1e-12);
  }
}

// n-point Gauss-Legendre integrates x^k exactly on [0,1] for k <= 2n-1, and not x^(2n).
TEST(GaussQuadrature, ExactDegree) {
  for (int n = 1; n <= 8; ++n) {
    const auto& r = gauss_legendre(n);
    double wsum = 0;
    for (double w : r.weights) wsum += w;
    EXPECT_NEAR(wsum, 1.0, 1e-14);
    for (int k = 0; k <= 2 * n - 1; ++k) {
      double s = 0;
      for (size_t i = 0; i < r.points.size(); ++i) s += r.weights[i] * std::pow(r.points[i], k);
      EXPECT_NEAR(s, 1.0 / (k + 1), 1e-14) << "n=" << n << " k=" << k;
    }
    double s = 0;
    for (size_t i = 0; i < r.points.size(); ++i) s += r.weights[i] * std::pow(r.points[i], 2 * n);
    EXPECT_GT(std::abs(s - 1.0 / (2 * n + 1)), 1e-12);
  }
}

}  // namespace imra::fem
