// Mode shapes: selection, display scaling, panels and labels.
#include "figures/mode_shapes.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "figures/test_support.hpp"

namespace imra::figures {
namespace {

TEST(ModeShapes, ReadsTheBasisModes) {
  const auto m = read_mode_shapes(test::fixture_results(), false, "fixture");
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m[0].label, "LAG1");
  EXPECT_EQ(m[2].kind, "torsion");
  EXPECT_EQ(m[1].x, (std::vector<double>{0.0, 0.25, 0.5, 0.75, 1.0}));
  EXPECT_EQ(read_mode_shapes(test::fixture_results(), true, "fixture").size(), 4u);
}

TEST(ModeShapes, ScaledToUnitLargestComponentWithPositiveSign) {
  const auto m = read_mode_shapes(test::fixture_results(), false, "fixture");
  const ModeShape lag = normalised(m[0]);  // largest entry v = -2.0 at the tip
  EXPECT_DOUBLE_EQ(lag.v.back(), 1.0);
  EXPECT_DOUBLE_EQ(lag.v[1], 0.05);
  const ModeShape flap = normalised(m[1]);  // w tip 1.0; v scaled by the same factor
  EXPECT_DOUBLE_EQ(flap.w.back(), 1.0);
  EXPECT_DOUBLE_EQ(flap.v.back(), 0.04);
  const ModeShape tors = normalised(m[2]);
  EXPECT_DOUBLE_EQ(tors.phi.back(), 1.0);
  EXPECT_DOUBLE_EQ(tors.phi[2], 0.25);
  ModeShape zero = m[0];
  zero.v.assign(5, 0.0);
  EXPECT_THROW(normalised(zero), FigureError);
}

TEST(ModeShapes, ThreePanelsEachModeNamedInItsOwn) {
  const plot::Figure f = mode_shapes(test::fixture_results());
  ASSERT_EQ(f.panels.size(), 3u);
  EXPECT_EQ(f.rows, 3);
  EXPECT_TRUE(f.share_x);
  EXPECT_NE(f.panels[0].ylabel.find("v/q_{max}"), std::string::npos);
  EXPECT_NE(f.panels[1].ylabel.find("w/q_{max}"), std::string::npos);
  EXPECT_NE(f.panels[2].ylabel.find("\\phi/q_{max}"), std::string::npos);
  EXPECT_NE(f.panels[0].title.find("max(|v|, |w|, |\\phi|) = 1"), std::string::npos);
  EXPECT_EQ(f.panels[2].xlabel, "Radial station x/R");
  auto labels = [&](int p) {
    std::vector<std::string> out;
    for (const auto& s : f.panels[static_cast<size_t>(p)].series)
      if (!s.label.empty()) out.push_back(s.label);
    return out;
  };
  EXPECT_EQ(labels(0), (std::vector<std::string>{"1st lag, 0.7/rev"}));
  EXPECT_EQ(labels(1), (std::vector<std::string>{"1st flap, 1.1/rev"}));
  EXPECT_EQ(labels(2), (std::vector<std::string>{"1st torsion, 3.2/rev"}));
  // Lag panel: the lag mode, and the flap mode's small lag component (0.04 at the tip);
  // the torsion mode has no lag and is not drawn there. Each drawn mode = a curve and its node markers.
  EXPECT_EQ(f.panels[0].series.size(), 4u);
  EXPECT_EQ(f.panels[2].series.size(), 2u);
  // The node markers carry the scaled nodal values.
  const plot::Series& lag_nodes = f.panels[0].series[2];
  EXPECT_EQ(lag_nodes.marker != plot::Marker::None, true);
  EXPECT_EQ(lag_nodes.line, plot::LineStyle::None);
  EXPECT_DOUBLE_EQ(lag_nodes.y.back(), 1.0);
  // The display curve passes through the nodes.
  const plot::Series& lag_curve = f.panels[0].series[0];
  EXPECT_DOUBLE_EQ(lag_curve.y.front(), 0.0);
  EXPECT_DOUBLE_EQ(lag_curve.y.back(), 1.0);
  EXPECT_GT(lag_curve.x.size(), 5u);
}

TEST(ModeShapes, NoBasisModeIsAnError) {
  nlohmann::json j = test::fixture_results();
  for (auto& m : j["modes"]) m["in_basis"] = false;
  EXPECT_THROW(mode_shapes(j), FigureError);
  j = test::fixture_results();
  j["modes"][1]["shape"].erase("phi");
  try {
    mode_shapes(j, {}, "r.json");
    FAIL();
  } catch (const FigureError& e) {
    EXPECT_NE(std::string(e.what()).find("r.json: modes[1] (FLAP1).shape: no 'phi'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace imra::figures
