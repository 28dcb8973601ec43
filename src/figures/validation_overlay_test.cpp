// Validation overlay: the case's checks become markers and tolerance bands.
#include "figures/validation_overlay.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "figures/test_support.hpp"

namespace imra::figures {
namespace {

// A case with two checks on FLAP1 (relative tolerance), one on LAG1 (absolute), one ignored.
void write_case(const test::TempDir& t) {
  std::filesystem::create_directories(t.path() / "case");
  std::filesystem::create_directories(t.path() / "ref");
  test::write_text(t / "case/case.txt",
                   "title   Fixture case\n"
                   "labels  modes\n"
                   "deck    fixture.deck\n"
                   "check  fan_plot.curves[FLAP1].frequency_per_rev[1]  tab:F1_1  1%\n"
                   "check  fan_plot.curves[FLAP1].frequency_per_rev[3]  tab:F1_3  1%\n"
                   "check  fan_plot.curves[LAG1].frequency_per_rev[2]   tab:L1_2  0.01\n"
                   "check  modes[FLAP1].frequency_per_rev               tab:F1_1  1%\n");
  test::write_text(t / "ref/tab.csv",
                   "# title: fixture table\n# kind: made up\n# source: this test\nid,value,note\n"
                   "F1_1,2.0,flap at 0.5\nF1_3,2.5,flap at 1.5\nL1_2,0.61,lag at 1.0\n");
}

TEST(ValidationOverlay, ReadsTheFanPlotChecksOfACase) {
  test::TempDir t;
  write_case(t);
  const ValidationOverlayData d = read_validation_overlay(t / "case", t / "ref");
  EXPECT_EQ(d.title, "Fixture case");
  ASSERT_EQ(d.points.size(), 3u);  // the modes[...] check is not a fan-plot point
  EXPECT_EQ(d.points[0].curve, "FLAP1");
  EXPECT_EQ(d.points[0].index, 1);
  EXPECT_DOUBLE_EQ(d.points[0].value, 2.0);
  EXPECT_TRUE(d.points[0].relative);
  EXPECT_DOUBLE_EQ(d.points[0].tolerance, 0.01);  // 1 % as a fraction
  EXPECT_FALSE(d.points[2].relative);
  EXPECT_DOUBLE_EQ(d.points[2].tolerance, 0.01);
  EXPECT_EQ(d.reference_label, "reference: tab");
}

TEST(ValidationOverlay, MarkersBandsAndDeviations) {
  test::TempDir t;
  write_case(t);
  const ValidationOverlayData d = read_validation_overlay(t / "case", t / "ref");
  const plot::Figure f = validation_overlay(test::fixture_results(), d);
  ASSERT_EQ(f.panels.size(), 2u);
  const plot::Axes& top = f.panels[0];
  // Lines: IMRA FLAP1, IMRA LAG1 (order of the case); then the reference markers.
  ASSERT_EQ(top.series.size(), 4u);
  EXPECT_EQ(top.series[0].label, "IMRA, 1st flap");
  EXPECT_EQ(top.series[0].y, (std::vector<double>{2.0, 2.1, 2.3, 2.5}));
  EXPECT_EQ(top.series[1].label, "IMRA, 1st lag");
  const plot::Series& ref = top.series[2];
  EXPECT_EQ(ref.label, "reference: tab");
  EXPECT_EQ(ref.line, plot::LineStyle::None);
  EXPECT_EQ(ref.x, (std::vector<double>{0.5, 1.5}));
  EXPECT_EQ(ref.y, (std::vector<double>{2.0, 2.5}));
  EXPECT_DOUBLE_EQ(ref.band_low[1], 2.5 * 0.99);
  EXPECT_DOUBLE_EQ(ref.band_high[1], 2.5 * 1.01);
  EXPECT_TRUE(top.series[3].label.empty());  // one legend entry for the reference
  EXPECT_DOUBLE_EQ(top.series[3].band_high[0], 0.62);

  const plot::Axes& dev = f.panels[1];
  // Two tolerance bands, widest first (0.01 absolute = 1.64 % of 0.61, then 1 %),
  // then the deviations of FLAP1 and LAG1.
  ASSERT_EQ(dev.series.size(), 4u);
  EXPECT_NE(dev.series[0].label.find("\\pm0.01: 1st lag"), std::string::npos) << dev.series[0].label;
  EXPECT_NEAR(dev.series[0].band_high[0], 100 * 0.01 / 0.61, 1e-12);
  EXPECT_NE(dev.series[1].label.find("\\pm1 %: 1st flap"), std::string::npos) << dev.series[1].label;
  EXPECT_DOUBLE_EQ(dev.series[1].band_high[0], 1.0);
  EXPECT_EQ(dev.series[1].x, (std::vector<double>{0.5, 1.5}));
  // FLAP1: 2.1 vs 2.0 at 0.5 (+5 %), 2.5 vs 2.5 at 1.5 (0 %).
  EXPECT_EQ(dev.series[2].x, (std::vector<double>{0.5, 1.5}));
  EXPECT_NEAR(dev.series[2].y[0], 5.0, 1e-12);
  EXPECT_NEAR(dev.series[2].y[1], 0.0, 1e-12);
  EXPECT_NEAR(dev.series[3].y[0], 100 * (0.6 - 0.61) / 0.61, 1e-12);
}

TEST(ValidationOverlay, ErrorsNameWhatIsMissing) {
  test::TempDir t;
  write_case(t);
  test::write_text(t / "ref/tab.csv", "# title: t\n# kind: k\n# source: s\nid,value,note\nF1_1,2.0,x\n");
  try {
    read_validation_overlay(t / "case", t / "ref");
    FAIL();
  } catch (const FigureError& e) {
    EXPECT_NE(std::string(e.what()).find("case.txt:5: no id 'F1_3' in reference table tab"), std::string::npos)
        << e.what();
  }
  write_case(t);
  const ValidationOverlayData d = read_validation_overlay(t / "case", t / "ref");
  nlohmann::json j = test::fixture_results();
  j["fan_plot"]["curves"].erase(1);  // no FLAP1
  try {
    validation_overlay(j, d, {}, "r.json");
    FAIL();
  } catch (const FigureError& e) {
    EXPECT_NE(std::string(e.what()).find("r.json: fan_plot has no curve FLAP1"), std::string::npos) << e.what();
  }
}

TEST(ValidationOverlay, TheCommittedFlapCase) {
  const std::string src = IMRA_SOURCE_DIR;
  const ValidationOverlayData d =
      read_validation_overlay(src + "/validation/cases/rotating_flap_uniform", src + "/reference");
  EXPECT_EQ(d.points.size(), 32u);  // 3 modes x 11 speeds, less F1_W9 (withheld by the table)
  EXPECT_EQ(d.tables, (std::vector<std::string>{"rotating_cantilever_wright1982"}));
}

}  // namespace
}  // namespace imra::figures
