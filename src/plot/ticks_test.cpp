// Unit tests of nice steps, limits, tick positions and labels.
#include "plot/ticks.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace imra::plot {
namespace {

const std::string kMinus = "\xE2\x88\x92";

TEST(Ticks, NiceStepUsesOneTwoTwoAndHalfFive) {
  for (double span : {0.013, 0.3, 1.0, 7.0, 360.0, 12345.0}) {
    for (int target : {3, 5, 8}) {
      const NiceStep s = nice_step(span, target);
      EXPECT_TRUE(s.mantissa == 1 || s.mantissa == 2 || s.mantissa == 2.5 || s.mantissa == 5) << span;
      const double n = span / s.value();
      EXPECT_GT(n, target / 2.6) << span << " " << target;
      EXPECT_LT(n, target * 2.6) << span << " " << target;
    }
  }
  EXPECT_DOUBLE_EQ(nice_step(1.0, 5).value(), 0.2);
}

TEST(Ticks, LinearTicksHaveNoFloatNoise) {
  const AxisTicks t = linear_ticks(0.0, 0.35, 7);  // step 0.05
  ASSERT_FALSE(t.major.empty());
  EXPECT_EQ(t.labels.front(), "0.00");
  bool saw_030 = false;
  for (const auto& s : t.labels) {
    EXPECT_LE(s.size(), 4u) << s;
    saw_030 = saw_030 || s == "0.30";
  }
  EXPECT_TRUE(saw_030);
  EXPECT_EQ(t.major[6], 0.3);  // exactly the double nearest 0.3
}

TEST(Ticks, LabelsUseTrueMinusAndNoNegativeZero) {
  const AxisTicks t = linear_ticks(-1.0, 1.0, 4);
  ASSERT_EQ(t.labels.size(), 5u);
  EXPECT_EQ(t.labels[0], kMinus + "1.0");
  EXPECT_EQ(t.labels[2], "0.0");
  EXPECT_EQ(format_tick(-0.0001, 2), "0.00");
}

TEST(Ticks, MinorTicksSubdivideMajors) {
  const AxisTicks t = linear_ticks(0.0, 10.0, 5);  // step 2 -> minor 0.5
  EXPECT_EQ(t.major.size(), 6u);
  EXPECT_EQ(t.minor.size(), 15u);
}

TEST(Ticks, TinyValuesGetAMultiplier) {
  const AxisTicks t = linear_ticks(0.0, 4e-5, 4);
  EXPECT_EQ(t.multiplier, "\\times10^{" + kMinus + "5}");
  EXPECT_EQ(t.labels.back(), "4");
}

TEST(Ticks, LogTicksAreDecades) {
  const AxisTicks t = log_ticks(1.0, 1e4);
  ASSERT_EQ(t.major.size(), 5u);
  EXPECT_EQ(t.major[2], 100.0);
  EXPECT_EQ(t.labels[0], "10^{0}");
  EXPECT_EQ(t.labels[4], "10^{4}");
  EXPECT_EQ(t.minor.size(), 4u * 8u);
  const AxisTicks small = log_ticks(1e-3, 1e-1);
  EXPECT_EQ(small.labels[0], "10^{" + kMinus + "3}");
}

TEST(Ticks, LogLimitsRoundOutToDecades) {
  const auto [a, b] = log_limits(0.03, 250.0);
  EXPECT_DOUBLE_EQ(a, 0.01);
  EXPECT_DOUBLE_EQ(b, 1000.0);
}

TEST(Ticks, NiceLimitsCoverDataAndStayNice) {
  // Independent axis: tight unless a tick is very close.
  auto [a, b] = nice_limits(0.0, 360.0, false, 7);
  EXPECT_EQ(a, 0.0);
  EXPECT_EQ(b, 360.0);
  std::tie(a, b) = nice_limits(0.0, 0.398, false, 5);
  EXPECT_DOUBLE_EQ(b, 0.4);
  // Value axis: a margin, ending on a tick when cheap.
  std::tie(a, b) = nice_limits(-0.9, 0.9, true, 6);
  EXPECT_DOUBLE_EQ(a, -1.0);
  EXPECT_DOUBLE_EQ(b, 1.0);
  std::tie(a, b) = nice_limits(-0.93, 0.93, true, 6);
  EXPECT_EQ(b, 1.2);  // exactly, no float noise
  std::tie(a, b) = nice_limits(0.0, 0.97, true, 5);  // no cheap tick: plain 5 % margin
  EXPECT_NEAR(a, -0.0485, 1e-12);
  EXPECT_NEAR(b, 0.97 + 0.0485, 1e-12);
  // Degenerate range opens a window.
  std::tie(a, b) = nice_limits(2.0, 2.0, true, 5);
  EXPECT_LT(a, 2.0);
  EXPECT_GT(b, 2.0);
}

TEST(Ticks, ExplicitTicksKeepGivenPositions) {
  const AxisTicks t = explicit_ticks({0, 90, 180, 270, 360, 450}, 0, 360, false);
  ASSERT_EQ(t.major.size(), 5u);
  EXPECT_EQ(t.labels[1], "90");
  const AxisTicks d = explicit_ticks({0.1, 0.25}, 0, 1, false);
  EXPECT_EQ(d.labels[0], "0.10");
  EXPECT_EQ(d.labels[1], "0.25");
}

}  // namespace
}  // namespace imra::plot
