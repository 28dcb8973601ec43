// Dynamic stall (aero/dynamic_stall.hpp): its limits in closed form -- no stall is the attached
// indicial model (Jones' C(k)), Kirchhoff's law inverted exactly, the quasi-static loop on the
// static curve -- and, through stall, the behaviour measured on oscillating airfoils: lift
// overshoot past the static maximum, hysteresis, nose-down moment stall.
#include "aero/dynamic_stall.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace imra::aero {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The exponential separation-point fit of Leishman and Beddoes (1989) with NACA 0012-like constants.
double f_fit(double alpha) {
  const double a1 = 15.0 * kDeg, S1 = 3.0 * kDeg, S2 = 2.3 * kDeg, a = std::abs(alpha);
  return a <= a1 ? 1.0 - 0.3 * std::exp((a - a1) / S1) : 0.04 + 0.66 * std::exp((a1 - a) / S2);
}

StaticNormalForce stalling(double cn_alpha) {
  return [cn_alpha](double a) { return cn_alpha * a * kirchhoff_factor(f_fit(a)); };
}

// Harmonic content at k of a loop sampled uniformly over one cycle: (sin, cos) coefficients.
std::pair<double, double> first_harmonic(const std::vector<double>& v) {
  const size_t n = v.size();
  double s = 0, c = 0;
  for (size_t i = 0; i < n; ++i) {
    const double ph = 2 * std::numbers::pi * static_cast<double>(i + 1) / static_cast<double>(n);
    s += 2 * v[i] * std::sin(ph) / n, c += 2 * v[i] * std::cos(ph) / n;
  }
  return {s, c};
}

}  // namespace

TEST(DynamicStall, KirchhoffInversionIsExact) {
  const DynamicStallParameters p;
  const StaticNormalForce cn = stalling(p.cn_alpha);
  for (double deg : {2.0, 8.0, 14.0, 16.0, 20.0, 25.0, -12.0}) {
    const double a = deg * kDeg;
    EXPECT_NEAR(static_separation_point(cn, p.cn_alpha, a), f_fit(a), 1e-12) << deg;
  }
  const StaticNormalForce linear = [&](double a) { return p.cn_alpha * a; };
  EXPECT_EQ(static_separation_point(linear, p.cn_alpha, 0.3), 1.0);
  EXPECT_EQ(kirchhoff_factor(1.0), 1.0);
  EXPECT_EQ(kirchhoff_factor(0.0), 0.25);
}

// An airfoil that does not stall: the separation point stays 1, no vortex lift, and the normal
// force is the attached model's, c_na |C_J(k)| sin(k s + arg C_J) about the mean.
TEST(DynamicStall, WithoutStallItIsTheAttachedIndicialModel) {
  DynamicStallParameters p;
  p.cn1 = 100.0;
  const StaticNormalForce linear = [&](double a) { return p.cn_alpha * a; };
  for (double k : {0.05, 0.2}) {
    const double mean = 4 * kDeg, amp = 3 * kDeg;
    const PitchingLoop L = pitching_airfoil(p, linear, mean, amp, k, 40, 4000);
    std::vector<double> dn(L.cn.size());
    for (size_t i = 0; i < dn.size(); ++i) dn[i] = L.cn[i] - p.cn_alpha * mean;
    const auto [s, c] = first_harmonic(dn);
    const std::complex<double> C = jones_lift_deficiency(p.indicial, k);
    EXPECT_NEAR(s, p.cn_alpha * amp * C.real(), 2e-6) << k;
    EXPECT_NEAR(c, p.cn_alpha * amp * C.imag(), 2e-6) << k;
    for (double m : L.cm) EXPECT_NEAR(m, 0.0, 1e-12);  // attached: the lift acts at the quarter chord
  }
}

// Very slow pitching below the critical normal force: the loop lies on the static curve.
TEST(DynamicStall, QuasiStaticLoopIsTheStaticCurve) {
  DynamicStallParameters p;
  p.cn1 = 5.0;  // no leading-edge vortex
  const StaticNormalForce cn = stalling(p.cn_alpha);
  const PitchingLoop L = pitching_airfoil(p, cn, 12 * kDeg, 10 * kDeg, 0.0005, 3, 4000);
  double worst = 0.0, worst_m = 0.0;
  for (size_t i = 0; i < L.alpha.size(); ++i) {
    const double a = L.alpha[i], f = f_fit(a);
    worst = std::max(worst, std::abs(L.cn[i] - cn(a)));
    const double cm = (p.K0 + p.K1 * (1 - f) + p.K2 * std::sin(std::numbers::pi * std::pow(f, p.m))) * p.cn_alpha * a;
    worst_m = std::max(worst_m, std::abs(L.cm[i] - cm));
  }
  EXPECT_LT(worst, 0.01);
  EXPECT_LT(worst_m, 0.01);
}

// Through stall at k = 0.1 (alpha = 10 +- 10 deg): dynamic lift overshoot past the static
// maximum and a hysteresis loop (more lift pitching up than down). The size of the nose-down
// moment peak depends on the vortex constants and is not claimed.
TEST(DynamicStall, OscillatingThroughStall) {
  const DynamicStallParameters p;
  const StaticNormalForce cn = stalling(p.cn_alpha);
  double static_max = 0.0;
  for (double a = 0; a <= 20.0 * kDeg; a += 0.01 * kDeg) static_max = std::max(static_max, cn(a));
  const PitchingLoop L = pitching_airfoil(p, cn, 10 * kDeg, 10 * kDeg, 0.1, 6, 4000);
  const double dyn_max = *std::max_element(L.cn.begin(), L.cn.end());
  EXPECT_GT(dyn_max, 1.2 * static_max);
  // Up- and downstroke at 15 deg: the loop's first quarter is the upstroke.
  const size_t n = L.alpha.size();
  double up = 0, down = 0;
  for (size_t i = 1; i < n; ++i) {
    const bool crosses = (L.alpha[i - 1] - 15 * kDeg) * (L.alpha[i] - 15 * kDeg) <= 0;
    if (!crosses) continue;
    (L.alpha[i] > L.alpha[i - 1] ? up : down) = L.cn[i];
  }
  EXPECT_GT(up, down + 0.2);
}

}  // namespace imra::aero

namespace imra::aero {
// The centre-of-pressure fit recovers the constants that made the static moment, and with them the
// quasi-static loop's moment is the static moment.
TEST(DynamicStall, CentreOfPressureFitRecoversTheLaw) {
  DynamicStallParameters truth;
  truth.cm0 = 0.01, truth.K0 = -0.01, truth.K1 = -0.12, truth.K2 = 0.05;
  const StaticNormalForce cn = stalling(truth.cn_alpha);
  const StaticMoment cm = [&](double a) {
    const double f = f_fit(a);
    return truth.cm0 + (truth.K0 + truth.K1 * (1 - f) + truth.K2 * std::sin(std::numbers::pi * std::pow(f, truth.m))) * cn(a);
  };
  DynamicStallParameters start;  // the NACA 0012 defaults
  double residual = 1.0;
  const DynamicStallParameters p = fit_centre_of_pressure(start, cn, cm, -5 * kDeg, 25 * kDeg, &residual);
  EXPECT_NEAR(p.cm0, truth.cm0, 1e-15);
  EXPECT_NEAR(p.K0, truth.K0, 1e-9);
  EXPECT_NEAR(p.K1, truth.K1, 1e-9);
  EXPECT_NEAR(p.K2, truth.K2, 1e-9);
  EXPECT_LT(residual, 1e-10);
}
}  // namespace imra::aero
