// Attached-flow indicial lift (aero/indicial_lift.hpp): Theodorsen's function against its published
// table, Jones' state-space model against Wagner's step response and Theodorsen's function, the
// quasi-steady limit, the frequency response of the time-domain states.
#include "aero/indicial_lift.hpp"

#include <gtest/gtest.h>

#include <ceres/jet.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "validation/reference_table.hpp"

namespace imra::aero {
namespace {

// Classical RK4 on the two states in the distance s (U / b = 1), alpha_34(s) given.
std::array<double, 2> march(const IndicialCoefficients& c, const std::function<double(double)>& alpha, double s_end,
                            double ds, std::array<double, 2> x, std::function<void(double, double)> sample = {}) {
  auto f = [&](double s, const std::array<double, 2>& y) { return attached_flow_rates(c, alpha(s), 1.0, 1.0, y); };
  const int n = static_cast<int>(std::lround(s_end / ds));
  for (int i = 0; i < n; ++i) {
    const double s = i * ds;
    const auto k1 = f(s, x);
    const auto k2 = f(s + ds / 2, {x[0] + ds / 2 * k1[0], x[1] + ds / 2 * k1[1]});
    const auto k3 = f(s + ds / 2, {x[0] + ds / 2 * k2[0], x[1] + ds / 2 * k2[1]});
    const auto k4 = f(s + ds, {x[0] + ds * k3[0], x[1] + ds * k3[1]});
    for (int j = 0; j < 2; ++j) x[j] += ds / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    if (sample) sample(s + ds, effective_angle_of_attack(c, alpha(s + ds), x));
  }
  return x;
}

}  // namespace

TEST(TheodorsenFunction, MatchesThePublishedTable) {
  const auto t = validation::read_reference_table(std::string(IMRA_SOURCE_DIR) + "/reference", "theodorsen_function");
  for (const char* k : {"0.1", "0.2", "0.5", "1.0"}) {
    const std::complex<double> C = theodorsen_function(std::stod(k));
    EXPECT_NEAR(C.real(), t.values.at(std::string("F_") + k).value, 1e-4) << k;
    EXPECT_NEAR(C.imag(), t.values.at(std::string("G_") + k).value, 1e-4) << k;
  }
  // The limits: C -> 1 as k -> 0, C -> 1/2 as k -> infinity.
  EXPECT_NEAR(std::abs(theodorsen_function(1e-5) - 1.0), 0.0, 1e-3);
  EXPECT_NEAR(std::abs(theodorsen_function(1e4) - 0.5), 0.0, 1e-4);
}

// Jones' approximation: exact at k = 0 and k -> infinity, within 0.015 of Theodorsen's function
// between (the largest difference, 0.0143, is near k = 0.3-0.5).
TEST(IndicialLift, JonesApproximatesTheodorsen) {
  const IndicialCoefficients c;
  EXPECT_NEAR(std::abs(jones_lift_deficiency(c, 0.0) - 1.0), 0.0, 1e-15);
  EXPECT_NEAR(std::abs(jones_lift_deficiency(c, 1e9) - 0.5), 0.0, 1e-9);
  double worst = 0.0;
  for (double k = 0.01; k <= 3.0; k *= 1.05) worst = std::max(worst, std::abs(jones_lift_deficiency(c, k) - theodorsen_function(k)));
  EXPECT_LT(worst, 0.015);
  EXPECT_GT(worst, 0.01);  // it is an approximation: not a copy of the closed form
}

// A step in alpha_34 from rest gives alpha_e(s) = phi(s), Jones' Wagner function; a constant
// alpha_34 from the steady states stays put (the quasi-steady loads).
TEST(IndicialLift, StepResponseIsWagnersFunctionAndSteadyStateIsQuasiSteady) {
  const IndicialCoefficients c;
  for (double s_end : {0.5, 2.0, 10.0, 40.0}) {
    const std::array<double, 2> x = march(c, [](double) { return 1.0; }, s_end, 1e-3, {0.0, 0.0});
    const double phi = 1.0 - c.A1 * std::exp(-c.b1 * s_end) - c.A2 * std::exp(-c.b2 * s_end);
    EXPECT_NEAR(effective_angle_of_attack(c, 1.0, x), phi, 1e-12) << s_end;
  }
  EXPECT_DOUBLE_EQ(effective_angle_of_attack(c, 1.0, {0.0, 0.0}), 0.5);  // Wagner: half the lift at once
  const double a = 0.07;
  const auto xs = steady_attached_flow_states(c, a);
  const auto r = attached_flow_rates(c, a, 3.0, 0.8, xs);
  EXPECT_EQ(r[0], 0.0);
  EXPECT_EQ(r[1], 0.0);
  EXPECT_NEAR(effective_angle_of_attack(c, a, xs), a, 1e-16);
}

// Harmonic alpha_34 = sin(k s): after the transient the time-domain alpha_e is |C_J| sin(k s + arg C_J).
TEST(IndicialLift, TimeDomainStatesHaveTheFrequencyResponseC_J) {
  const IndicialCoefficients c;
  for (double k : {0.05, 0.2, 0.8}) {
    const double period = 2 * std::numbers::pi / k;
    const double s_transient = 300.0 / c.b1 > 20 * period ? 300.0 / c.b1 : 20 * period;  // e^-300... decayed
    double ca = 0.0, sa = 0.0;
    int count = 0;
    const double s0 = std::ceil(s_transient / period) * period;
    const double ds = period / 2000;
    march(c, [k](double s) { return std::sin(k * s); }, s0 + period, ds, {0.0, 0.0}, [&](double s, double ae) {
      if (s <= s0 + 1e-9) return;
      ca += ae * std::cos(k * s), sa += ae * std::sin(k * s), ++count;
    });
    const std::complex<double> measured(2 * sa / count, 2 * ca / count);  // ae = Re(C) sin + Im(C) cos
    const std::complex<double> expected = jones_lift_deficiency(c, k);
    EXPECT_NEAR(measured.real(), expected.real(), 1e-8) << k;
    EXPECT_NEAR(measured.imag(), expected.imag(), 1e-8) << k;
  }
}

// The rates are written for any scalar: their AD derivatives are the analytic ones.
TEST(IndicialLift, DerivativesByAD) {
  using J = ceres::Jet<double, 3>;
  const IndicialCoefficients c;
  const std::array<J, 2> x{J(0.01, 0), J(0.02, 1)};
  const J a(0.05, 2);
  const auto r = attached_flow_rates(c, a, J(2.0), 0.91, x);
  EXPECT_DOUBLE_EQ(r[0].v[0], -2.0 * 0.91 * c.b1);
  EXPECT_DOUBLE_EQ(r[0].v[2], 2.0 * 0.91 * c.b1 * c.A1);
  EXPECT_DOUBLE_EQ(r[1].v[1], -2.0 * 0.91 * c.b2);
  const J ae = effective_angle_of_attack(c, a, x);
  EXPECT_DOUBLE_EQ(ae.v[2], 1.0 - c.A1 - c.A2);
  EXPECT_DOUBLE_EQ(ae.v[0], 1.0);
}

}  // namespace imra::aero
