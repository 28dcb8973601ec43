#include "aero/inflow.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace imra::aero {

// Hover: lambda = sqrt(C_T / 2) (momentum theory, e.g. Johnson, Helicopter Theory, Sec. 2-3).
TEST(Inflow, HoverMomentumTheory) {
  for (double ct : {0.002, 0.005, 0.01}) {
    const UniformInflow u = glauert_inflow(ct, 0.0, 0.0);
    ASSERT_TRUE(u.converged);
    EXPECT_NEAR(u.lambda, std::sqrt(ct / 2.0), 1e-14);
  }
}

// Forward flight: the solution satisfies Glauert's equation, and at high speed
// lambda_i -> C_T / (2 mu) (the mu^2 >> lambda^2 limit).
TEST(Inflow, GlauertForwardFlight) {
  const double ct = 0.005;
  for (double mu : {0.05, 0.1, 0.2, 0.3, 0.4}) {
    for (double alpha : {0.0, 0.05, -0.05}) {
      const UniformInflow u = glauert_inflow(ct, mu, alpha);
      ASSERT_TRUE(u.converged) << mu << " " << alpha;
      EXPECT_NEAR(u.lambda, mu * std::tan(alpha) + ct / (2 * std::sqrt(mu * mu + u.lambda * u.lambda)), 1e-14);
    }
  }
  const UniformInflow fast = glauert_inflow(ct, 1.0, 0.0);
  EXPECT_NEAR(fast.lambda_i, ct / 2.0, 1e-4 * ct);
  EXPECT_THROW(glauert_inflow(0.0, 0.1, 0.0), std::invalid_argument);
}

// Drees: ky = -2 mu; kx from the wake skew chi = atan(mu / lambda), checked
// against the same law written without the angle (1/sin chi = sqrt(1 + (lambda/mu)^2),
// cot chi = lambda/mu), kx = 4/3 [(1 - 1.8 mu^2) sqrt(1 + (lambda/mu)^2) - lambda/mu],
// evaluated by hand: 0.98957277 at (0.3, 0.03) and 0.79721250 at (0.1, 0.05); in the
// edgewise limit lambda -> 0, kx -> 4/3 (1 - 1.8 mu^2). The mean over the disk of the
// linear inflow is lambda_0 (the first harmonics average to zero over psi).
TEST(Inflow, DreesCoefficients) {
  const double mu = 0.3, lambda = 0.03;
  const DreesCoefficients k = drees_coefficients(mu, lambda);
  EXPECT_NEAR(k.wake_skew, std::numbers::pi / 2 - std::atan(lambda / mu), 1e-15);
  EXPECT_NEAR(k.kx, 0.98957277, 1e-8);
  EXPECT_NEAR(drees_coefficients(0.1, 0.05).kx, 0.79721250, 1e-8);
  EXPECT_NEAR(drees_coefficients(0.2, 1e-12).kx, 4.0 / 3.0 * (1 - 1.8 * 0.04), 1e-10);
  EXPECT_DOUBLE_EQ(k.ky, -0.6);
  double mean = 0;
  const int n = 360;
  for (int i = 0; i < n; ++i) mean += drees_inflow(k, 0.02, 0.7, 2 * std::numbers::pi * i / n) / n;
  EXPECT_NEAR(mean, 0.02, 1e-15);
  const DreesCoefficients h = drees_coefficients(0.0, 0.05);
  EXPECT_EQ(h.kx, 0.0);
  EXPECT_EQ(h.ky, 0.0);
}

}  // namespace imra::aero
