// Box section drawing: patches to scale, fills by ply angle, annotations, pixels.
#include "figures/box_section.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "figures/test_support.hpp"

namespace imra::figures {
namespace {

BoxSectionData box() {
  BoxSectionData d;
  d.box = {120.0, 30.0, 2.0, 3.0};
  d.lambda_deg = 30.0;
  d.unit = "mm";
  return d;
}

bool same(const plot::Color& a, const plot::Color& b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

TEST(BoxSection, SixPatchesFilledByPlyAngleToScale) {
  const plot::Figure f = box_section(box());
  const plot::Axes& a = f.panels.at(0);
  EXPECT_TRUE(a.equal_aspect);
  // Six patches of thin_walled_box, then the two key swatches.
  ASSERT_EQ(a.polygons.size(), 8u);
  int zero = 0, lambda = 0;
  for (size_t i = 0; i < 6; ++i) {
    ASSERT_TRUE(a.polygons[i].fill);
    zero += same(*a.polygons[i].fill, box_fill(0));
    lambda += same(*a.polygons[i].fill, box_fill(1));
  }
  EXPECT_EQ(zero, 4);    // top, bottom, two outer halves
  EXPECT_EQ(lambda, 2);  // two inner halves
  // Top flange: full width c = 120, from z = 13 to 15.
  const plot::Polygon& top = a.polygons[0];
  EXPECT_DOUBLE_EQ(*std::min_element(top.x.begin(), top.x.end()), -60.0);
  EXPECT_DOUBLE_EQ(*std::max_element(top.x.begin(), top.x.end()), 60.0);
  EXPECT_DOUBLE_EQ(*std::min_element(top.y.begin(), top.y.end()), 13.0);
  EXPECT_DOUBLE_EQ(*std::max_element(top.y.begin(), top.y.end()), 15.0);
  // LE inner half: y0 from 57 to 58.5 (the inner t2/2).
  const plot::Polygon& lei = a.polygons[3];
  EXPECT_DOUBLE_EQ(*std::min_element(lei.x.begin(), lei.x.end()), 57.0);
  EXPECT_DOUBLE_EQ(*std::max_element(lei.x.begin(), lei.x.end()), 58.5);
  EXPECT_EQ(f.panels[0].xlabel, "Chordwise y_0 (mm), + toward the leading edge");
}

TEST(BoxSection, PlyAngleAnnotationsAndElasticAxis) {
  const plot::Figure f = box_section(box());
  const plot::Axes& a = f.panels.at(0);
  int zero = 0, lam = 0, ea = 0;
  for (const auto& t : a.texts) {
    zero += t.text == "0\\deg";
    lam += t.text == "\\Lambda = 30\\deg";
    ea += t.text == "elastic axis";
  }
  EXPECT_EQ(zero, 4);  // top and bottom flanges, outer halves of both vertical flanges
  EXPECT_EQ(lam, 2);   // inner halves
  EXPECT_EQ(ea, 1);
  const bool marker = std::any_of(a.series.begin(), a.series.end(), [](const plot::Series& s) {
    return s.marker == plot::Marker::Plus && s.x == std::vector<double>{0.0} && s.y == std::vector<double>{0.0};
  });
  EXPECT_TRUE(marker);
  BoxSectionData no_angle = box();
  no_angle.lambda_deg.reset();
  int symbol = 0;
  const plot::Figure plain = box_section(no_angle);  // a named figure: a range-for over a temporary's member dangles
  for (const auto& t : plain.panels[0].texts) symbol += t.text == "\\Lambda";
  EXPECT_EQ(symbol, 2);
}

TEST(BoxSection, EqualAspectAndFillPixels) {
  const plot::Figure f = box_section(box());
  const plot::PanelGeometry g = plot::layout(f).front();
  EXPECT_NEAR(g.width_px / (g.x1 - g.x0), g.height_px / (g.y1 - g.y0), 1e-6);  // one mm is one mm
  const plot::Image img = plot::render(f);
  auto rgb = [&](double y, double z) {
    const int x = static_cast<int>(g.x_to_px(y)), r = static_cast<int>(g.y_to_px(z));
    const size_t i = (static_cast<size_t>(r) * img.width + x) * 4;
    return std::array<int, 3>{img.rgba[i], img.rgba[i + 1], img.rgba[i + 2]};
  };
  auto expect_colour = [&](double y, double z, const plot::Color& c, const char* what) {
    const auto p = rgb(y, z);
    EXPECT_NEAR(p[0], c.r * 255, 3) << what;
    EXPECT_NEAR(p[1], c.g * 255, 3) << what;
    EXPECT_NEAR(p[2], c.b * 255, 3) << what;
  };
  expect_colour(20.0, 14.0, box_fill(0), "top flange");
  expect_colour(57.75, 8.0, box_fill(1), "LE inner half");
  expect_colour(59.25, 8.0, box_fill(0), "LE outer half");
  expect_colour(-57.75, 8.0, box_fill(1), "TE inner half");
  expect_colour(30.0, 6.0, plot::Color{1, 1, 1}, "inside the cell");
}

TEST(BoxSection, ImpossibleBoxIsAnError) {
  BoxSectionData d = box();
  d.box.t2 = 70.0;  // 2 t2 > c
  EXPECT_THROW(box_section(d), FigureError);
}

}  // namespace
}  // namespace imra::figures
