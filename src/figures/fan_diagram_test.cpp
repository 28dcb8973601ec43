// Fan diagram: series from the results fixture, n/rev lines, pixels where layout() puts them.
#include "figures/fan_diagram.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "figures/test_support.hpp"

namespace imra::figures {
namespace {

// The labelled series (the mode curves) of the fan diagram's panel.
std::vector<const plot::Series*> curves(const plot::Figure& f) {
  std::vector<const plot::Series*> out;
  for (const auto& s : f.panels.at(0).series)
    if (!s.label.empty()) out.push_back(&s);
  return out;
}

TEST(FanDiagram, BasisCurvesLabelledAndMapped) {
  const plot::Figure f = fan_diagram(test::fixture_results());
  ASSERT_EQ(f.panels.size(), 1u);
  const auto c = curves(f);
  ASSERT_EQ(c.size(), 3u);  // FLAP2 is not in the modal basis
  EXPECT_EQ(c[0]->label, "1st lag");
  EXPECT_EQ(c[1]->label, "1st flap");
  EXPECT_EQ(c[2]->label, "1st torsion");
  EXPECT_EQ(c[1]->x, (std::vector<double>{0.0, 0.5, 1.0, 1.5}));
  EXPECT_EQ(c[1]->y, (std::vector<double>{2.0, 2.1, 2.3, 2.5}));
  // The null frequency of TORS1 at the last speed is left out, not drawn as a value.
  EXPECT_EQ(c[2]->x, (std::vector<double>{0.0, 0.5, 1.0}));
  EXPECT_EQ(c[2]->y, (std::vector<double>{3.0, 3.1, 3.2}));
  EXPECT_EQ(f.title, "Fan diagram: Fixture blade");
  EXPECT_EQ(f.panels[0].xlabel, "Rotor speed \\Omega/\\Omega_0");
  // Nominal speed marker.
  const auto& refs = f.panels[0].ref_lines;
  EXPECT_TRUE(std::any_of(refs.begin(), refs.end(), [](const plot::RefLine& r) {
    return r.kind == plot::RefLine::Vertical && r.value == 1.0 && r.style == plot::LineStyle::DashDot;
  }));
}

TEST(FanDiagram, SelectAllDrawsEveryCurve) {
  FigureOptions o;
  o.all_modes = true;
  const plot::Figure f = fan_diagram(test::fixture_results(), o);  // curves point into it
  const auto c = curves(f);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[3]->label, "2nd flap");
}

TEST(FanDiagram, NPerRevLinesStartAtTheOriginWithSlopeN) {
  const plot::Figure f = fan_diagram(test::fixture_results());
  const plot::Axes& a = f.panels[0];
  ASSERT_TRUE(a.xlim && a.ylim);
  EXPECT_EQ(a.ylim->first, 0.0);
  const std::vector<int> ns = n_per_rev_lines(a.xlim->second, a.ylim->second);
  std::vector<const plot::Series*> lines;
  for (const auto& s : a.series)
    if (s.label.empty()) lines.push_back(&s);
  ASSERT_EQ(lines.size(), ns.size());
  for (size_t i = 0; i < ns.size(); ++i) {
    ASSERT_EQ(lines[i]->x.size(), 2u);
    EXPECT_DOUBLE_EQ(lines[i]->x[0], 0.0);
    EXPECT_DOUBLE_EQ(lines[i]->y[0], 0.0);
    EXPECT_NEAR(lines[i]->y[1], ns[i] * lines[i]->x[1], 1e-12);
    EXPECT_LE(lines[i]->y[1], a.ylim->second + 1e-12);
    EXPECT_LE(lines[i]->x[1], a.xlim->second + 1e-12);
  }
  // One label per line.
  int labels = 0;
  for (const auto& t : a.texts) labels += t.text.find("/rev") != std::string::npos;
  EXPECT_EQ(labels, static_cast<int>(ns.size()));
}

TEST(FanDiagram, NPerRevLineChoice) {
  EXPECT_EQ(n_per_rev_lines(1.2, 9.0), (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8}));
  EXPECT_EQ(n_per_rev_lines(1.5, 4.0), (std::vector<int>{1, 2, 3}));
  const auto many = n_per_rev_lines(10.0, 80.0);  // 79 would fit: every 10th
  EXPECT_EQ(many.front(), 10);
  EXPECT_LE(many.size(), 12u);
}

TEST(FanDiagram, MissingFanPlotIsAnError) {
  nlohmann::json j = test::fixture_results();
  j.erase("fan_plot");
  try {
    fan_diagram(j, {}, "out/x.json");
    FAIL() << "no error";
  } catch (const FigureError& e) {
    EXPECT_NE(std::string(e.what()).find("out/x.json: no 'fan_plot'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("FANPLOT"), std::string::npos) << e.what();
  }
}

TEST(FanDiagram, MalformedCurveIsAnError) {
  nlohmann::json j = test::fixture_results();
  j["fan_plot"]["curves"][0]["frequency_per_rev"] = {1.0, 2.0};
  EXPECT_THROW(fan_diagram(j), FigureError);
  j = test::fixture_results();
  j["fan_plot"]["curves"][1]["frequency_per_rev"][2] = "fast";
  EXPECT_THROW(fan_diagram(j), FigureError);
}

// The 1/rev line is drawn where layout() says y = x lies, and nowhere near it
// off the line (a dotted grey stroke: some pixel of every short stretch is dark).
TEST(FanDiagram, OnePerRevLinePassesThroughPredictedPixels) {
  const plot::Figure f = fan_diagram(test::fixture_results());
  const plot::PanelGeometry g = plot::layout(f).front();
  const plot::Image img = plot::render(f);
  auto px = [&](int x, int y) {
    const size_t i = (static_cast<size_t>(y) * img.width + x) * 4;
    return std::array<int, 3>{img.rgba[i], img.rgba[i + 1], img.rgba[i + 2]};
  };
  auto dark_grey_near = [&](double xd, double yd, int r) {
    const int cx = static_cast<int>(g.x_to_px(xd)), cy = static_cast<int>(g.y_to_px(yd));
    for (int y = cy - r; y <= cy + r; ++y)
      for (int x = cx - r; x <= cx + r; ++x) {
        const auto c = px(x, y);
        if (c[0] < 205 && std::abs(c[0] - c[1]) < 12 && std::abs(c[1] - c[2]) < 12) return true;
      }
    return false;
  };
  int hits = 0, misses_off = 0;
  const double xs[] = {0.7, 0.8, 0.9, 1.1, 1.2};
  for (double x : xs) {
    hits += dark_grey_near(x, x, 3);
    // 0.45 rev above the line: no stroke there (only background and light grid).
    misses_off += !dark_grey_near(x, x + 0.45, 2);
  }
  EXPECT_GE(hits, 4) << "the 1/rev line is not where layout() predicts";
  EXPECT_EQ(misses_off, 5);
}

}  // namespace
}  // namespace imra::figures
