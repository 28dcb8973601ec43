// Vibratory hub loads figure: the "hub_loads" member read and checked, the root-load panels
// closed over the revolution, one bar per component and harmonic at the amplitude.
#include "figures/hub_loads.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "figures/forward_flight_data.hpp"

namespace imra::figures {
namespace {

// A synthetic results file: root loads r_c(psi) = (c + 1) sin(psi + c), 2 harmonics.
nlohmann::json synthetic() {
  nlohmann::json h;
  h["blades"] = 4;
  std::vector<double> az;
  for (int j = 0; j < 36; ++j) az.push_back(10.0 * j);
  h["azimuth_deg"] = az;
  const char* rn[6] = {"FX", "FY", "FZ", "MX", "MY", "MZ"};
  const char* hn[6] = {"CH", "CY", "CT", "CMX", "CMY", "CMZ"};
  for (int c = 0; c < 6; ++c) {
    std::vector<double> v;
    for (double p : az) v.push_back((c + 1) * std::sin(p * M_PI / 180 + c));
    h["root"][rn[c]] = v;
  }
  for (int k = 1; k <= 2; ++k) {
    nlohmann::json m;
    m["order"] = 4 * k;
    for (int c = 0; c < 6; ++c) m["amplitude"][hn[c]] = 0.1 * k + 0.01 * c;
    h["harmonics"].push_back(m);
  }
  return {{"title", "synthetic"}, {"hub_loads", h}};
}

TEST(HubLoadsFigure, ReadsTheHubLoadsMember) {
  const HubLoadsData d = read_hub_loads(synthetic(), "s.json");
  EXPECT_EQ(d.blades, 4);
  ASSERT_EQ(d.psi_deg.size(), 36u);
  EXPECT_NEAR(d.root[2][9], 3 * std::sin(M_PI / 2 + 2), 1e-15);
  ASSERT_EQ(d.harmonics.size(), 2u);
  EXPECT_EQ(d.harmonics[1].order, 8);
  EXPECT_DOUBLE_EQ(d.harmonics[1].amplitude[5], 0.25);
}

TEST(HubLoadsFigure, RootLoadPanelsAndOneBarPerComponentAndHarmonic) {
  const plot::Figure f = hub_loads_figure(synthetic(), {}, "s.json");
  ASSERT_EQ(f.panels.size(), 3u);
  EXPECT_EQ(f.width_px, 1000);
  EXPECT_EQ(f.height_px, 900);
  for (int p = 0; p < 2; ++p) {
    ASSERT_EQ(f.panels[static_cast<size_t>(p)].series.size(), 3u);
    const plot::Series& s = f.panels[static_cast<size_t>(p)].series[0];
    ASSERT_EQ(s.x.size(), 37u);  // closed at 360
    EXPECT_DOUBLE_EQ(s.x.back(), 360.0);
    EXPECT_DOUBLE_EQ(s.y.back(), s.y.front());
  }
  const plot::Axes& bars = f.panels[2];
  ASSERT_EQ(bars.polygons.size(), 12u);  // 2 harmonics x 6 components
  // Harmonic 2 (8/rev) of C_Mz: the last bar, its top at the amplitude, right of harmonic 1's.
  const plot::Polygon& b = bars.polygons.back();
  EXPECT_DOUBLE_EQ(b.y[2], 0.25);
  EXPECT_GT(b.x[0], bars.polygons[5].x[0]);
  EXPECT_LT(b.x[1], 6.5);
  ASSERT_EQ(bars.series.size(), 2u);
  EXPECT_EQ(bars.series[1].label, "8/rev");
}

TEST(HubLoadsFigure, MissingMemberNamesTheCard) {
  try {
    hub_loads_figure(nlohmann::json{{"title", "x"}}, {}, "run.json");
    FAIL() << "no error";
  } catch (const FigureError& e) {
    EXPECT_NE(std::string(e.what()).find("run.json: no 'hub_loads' member"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("HUBLOAD card"), std::string::npos);
  }
  nlohmann::json j = synthetic();
  j["hub_loads"]["root"]["MZ"] = std::vector<double>{1.0};
  EXPECT_THROW(hub_loads_figure(j, {}, "run.json"), FigureError);
}

}  // namespace
}  // namespace imra::figures
