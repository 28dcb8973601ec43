// Pixel-level tests of render() against the geometry reported by layout().
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "plot/figure.hpp"
#include "plot/gl_canvas.hpp"

namespace imra::plot {
namespace {

struct Rgb {
  int r, g, b;
};

Rgb at(const Image& img, int x, int y) {
  const unsigned char* p = &img.rgba[(static_cast<std::size_t>(y) * img.width + x) * 4];
  return {p[0], p[1], p[2]};
}
bool white(Rgb c) { return c.r == 255 && c.g == 255 && c.b == 255; }
bool dark(Rgb c) { return c.r + c.g + c.b < 3 * 110; }

// Dark pixels in [x0, x1) x [y0, y1).
int count_dark(const Image& img, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = std::max(0, y0); y < std::min(img.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(img.width, x1); ++x) n += dark(at(img, x, y));
  return n;
}
int count_non_white(const Image& img, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = std::max(0, y0); y < std::min(img.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(img.width, x1); ++x) n += !white(at(img, x, y));
  return n;
}

// One panel, limits [0, 1] x [0, 1], a black horizontal line at y = 0.5.
Figure line_figure() {
  Figure fig;
  fig.width_px = 600;
  fig.height_px = 400;
  Axes ax;
  ax.grid = false;
  ax.legend = Axes::Legend::None;
  ax.xlim = std::pair{0.0, 1.0};
  ax.ylim = std::pair{0.0, 1.0};
  Series s;
  s.x = {0.0, 1.0};
  s.y = {0.5, 0.5};
  s.color = Color{0, 0, 0};
  s.line_width = 2.0;
  ax.series.push_back(s);
  fig.panels.push_back(ax);
  return fig;
}

TEST(Render, ImageHasFigureSize) {
  const Image img = render(line_figure());
  EXPECT_EQ(img.width, 600);
  EXPECT_EQ(img.height, 400);
  EXPECT_EQ(img.rgba.size(), 600u * 400u * 4u);
}

TEST(Render, HorizontalLinePaintsPredictedRow) {
  const Figure fig = line_figure();
  const auto geo = layout(fig);
  ASSERT_EQ(geo.size(), 1u);
  const PanelGeometry& g = geo[0];
  const Image img = render(fig);
  const double y = g.y_to_px(0.5);
  EXPECT_NEAR(y, g.top_px + g.height_px / 2, 1e-9);
  const int row = static_cast<int>(std::floor(y));
  for (int x = static_cast<int>(g.left_px) + 20; x < g.left_px + g.width_px - 20; x += 7) {
    // The 2-px line centred on y covers rows y-1 and y fully.
    EXPECT_TRUE(dark(at(img, x, row))) << x;
    EXPECT_TRUE(dark(at(img, x, row - 1))) << x;
    for (int d : {-30, -10, -4, 3, 10, 30}) EXPECT_TRUE(white(at(img, x, row + d))) << x << " " << d;
  }
}

TEST(Render, AxesBoxIsWhereLayoutSays) {
  const Figure fig = line_figure();
  const PanelGeometry g = layout(fig)[0];
  const Image img = render(fig);
  const int L = static_cast<int>(g.left_px), T = static_cast<int>(g.top_px);
  const int R = static_cast<int>(g.left_px + g.width_px), B = static_cast<int>(g.top_px + g.height_px);
  const int mx = (L + R) / 2 + 3, my = (T + B) / 2 + 40;
  EXPECT_TRUE(dark(at(img, mx, T - 1)));
  EXPECT_TRUE(dark(at(img, mx, B)));
  EXPECT_TRUE(dark(at(img, L - 1, my)));
  EXPECT_TRUE(dark(at(img, R, my)));
  // Just inside and outside the box lines (away from ticks) is white.
  for (auto [x, y] : {std::pair{mx, T}, {mx, B - 1}, {L, my}, {R - 1, my}, {mx, T - 2}, {R + 1, my}, {mx + 1, B + 1}})
    EXPECT_TRUE(white(at(img, x, y))) << x << "," << y;
}

TEST(Render, BackgroundStaysWhiteOutsideContent) {
  const Figure fig = line_figure();
  const PanelGeometry g = layout(fig)[0];
  const Image img = render(fig);
  // No title and no labels: above the box (beyond half a tick label) and right of it is empty.
  EXPECT_EQ(count_non_white(img, 0, 0, img.width, static_cast<int>(g.top_px) - 12), 0);
  EXPECT_EQ(count_non_white(img, static_cast<int>(g.left_px + g.width_px) + 1 + 15, 0, img.width, img.height), 0);
  EXPECT_TRUE(white(at(img, 0, 0)));
  EXPECT_TRUE(white(at(img, img.width - 1, img.height - 1)));
}

TEST(Render, TicksAndTickLabelsAppear) {
  const Figure fig = line_figure();
  const PanelGeometry g = layout(fig)[0];
  const Image img = render(fig);
  const int B = static_cast<int>(g.top_px + g.height_px);
  // Inward major tick at x = 0.5 on the bottom axis.
  const int c = static_cast<int>(std::floor(g.x_to_px(0.5)));
  EXPECT_TRUE(dark(at(img, c, B - 3)));
  // Tick labels below the box and left of it.
  EXPECT_GT(count_dark(img, static_cast<int>(g.left_px), B + 3, static_cast<int>(g.left_px + g.width_px), B + 25), 20);
  EXPECT_GT(count_dark(img, 0, static_cast<int>(g.top_px), static_cast<int>(g.left_px) - 2, B), 20);
}

TEST(Render, AxisLabelAndTitleTextRender) {
  Figure with = line_figure();
  with.panels[0].xlabel = "Azimuth \\psi (deg)";
  with.panels[0].ylabel = "\\theta_G (deg)";
  with.panels[0].title = "C_T/\\sigma";
  Figure without = line_figure();
  for (const Figure* f : {&with, &without}) {
    const PanelGeometry g = layout(*f)[0];
    const Image img = render(*f);
    const int B = static_cast<int>(g.top_px + g.height_px), T = static_cast<int>(g.top_px);
    const int L = static_cast<int>(g.left_px), R = static_cast<int>(g.left_px + g.width_px);
    const int below = count_dark(img, L, B + 26, R, img.height);  // under the tick labels
    const int above = count_dark(img, 0, 0, img.width, T - 12);   // over the box and its top label
    // Rotated y label: starts at the 10-px outer pad; without it that strip is empty.
    const int left = f == &with ? count_dark(img, 0, T, 30, B) : count_dark(img, 0, 0, 10, img.height);
    if (f == &with) {
      EXPECT_GT(below, 30);
      EXPECT_GT(above, 30);
      EXPECT_GT(left, 30);
    } else {
      EXPECT_EQ(below, 0);
      EXPECT_EQ(above, 0);
      EXPECT_EQ(left, 0);
    }
  }
}

TEST(Render, LegendDrawsOnlyWhenLabelled) {
  Figure fig = line_figure();
  fig.panels[0].series[0].y = {0.1, 0.1};
  fig.panels[0].legend = Axes::Legend::UpperRight;
  const PanelGeometry g0 = layout(fig)[0];
  const Image none = render(fig);
  fig.panels[0].series[0].label = "Case A, \\mu = 0.2";
  const PanelGeometry g = layout(fig)[0];
  EXPECT_EQ(g.top_px, g0.top_px);
  const Image img = render(fig);
  const int x0 = static_cast<int>(g.left_px + g.width_px / 2), x1 = static_cast<int>(g.left_px + g.width_px);
  const int y0 = static_cast<int>(g.top_px) + 8, y1 = static_cast<int>(g.top_px) + 60;
  EXPECT_EQ(count_non_white(none, x0, y0, x1 - 8, y1), 0);
  EXPECT_GT(count_dark(img, x0, y0, x1 - 8, y1), 60);  // frame, sample line and text
}

TEST(Render, LogAxisMapsDecadesEvenly) {
  Figure fig = line_figure();
  Axes& ax = fig.panels[0];
  ax.xlog = true;
  ax.xlim = std::pair{1.0, 1e4};
  ax.series[0].x = {100.0, 100.0};
  ax.series[0].y = {0.0, 1.0};
  const PanelGeometry g = layout(fig)[0];
  const double d1 = g.x_to_px(10) - g.x_to_px(1), d2 = g.x_to_px(100) - g.x_to_px(10);
  const double d3 = g.x_to_px(1e4) - g.x_to_px(1e3);
  EXPECT_NEAR(d1, g.width_px / 4, 1e-9);
  EXPECT_NEAR(d2, d1, 1e-9);
  EXPECT_NEAR(d3, d1, 1e-9);
  const Image img = render(fig);
  const int col = static_cast<int>(std::floor(g.x_to_px(100)));
  const int row = static_cast<int>(g.top_px + g.height_px / 3);
  EXPECT_TRUE(dark(at(img, col, row)));
  EXPECT_TRUE(white(at(img, col + 10, row)));
  // Decade ticks at 10 and 1000 on the bottom axis.
  const int B = static_cast<int>(g.top_px + g.height_px);
  EXPECT_TRUE(dark(at(img, static_cast<int>(std::floor(g.x_to_px(10))), B - 4)));
  EXPECT_TRUE(dark(at(img, static_cast<int>(std::floor(g.x_to_px(1000))), B - 4)));
}

TEST(Render, DashedLineHasGaps) {
  Figure fig = line_figure();
  fig.panels[0].series[0].line = LineStyle::Dashed;
  const PanelGeometry g = layout(fig)[0];
  const Image img = render(fig);
  const int row = static_cast<int>(std::floor(g.y_to_px(0.5)));
  int on = 0, off = 0;
  for (int x = static_cast<int>(g.left_px) + 10; x < g.left_px + g.width_px - 10; ++x) {
    if (dark(at(img, x, row))) ++on;
    if (white(at(img, x, row))) ++off;
  }
  EXPECT_GT(on, 100);
  EXPECT_GT(off, 50);
}

TEST(Render, MarkersBandsAndPolygons) {
  Figure fig = line_figure();
  Axes& ax = fig.panels[0];
  ax.series[0].line = LineStyle::None;
  ax.series[0].marker = Marker::Square;
  ax.series[0].marker_size = 10;
  ax.series[0].x = {0.25};
  ax.series[0].y = {0.75};
  Series band;
  band.x = {0.0, 1.0};
  band.y = {0.2, 0.2};
  band.band_low = {0.1, 0.1};
  band.band_high = {0.3, 0.3};
  band.color = Color{0, 0, 1};
  ax.series.push_back(band);
  // A square ring with a hole (even-odd): outer ring then inner ring.
  Polygon ring;
  ring.x = {0.6, 0.9, 0.9, 0.6, 0.6, 0.7, 0.8, 0.8, 0.7, 0.7};
  ring.y = {0.6, 0.6, 0.9, 0.9, 0.6, 0.7, 0.7, 0.8, 0.8, 0.7};
  ring.fill = Color{1, 0, 0};
  ring.edge_width = 0;
  ax.polygons.push_back(ring);
  const PanelGeometry g = layout(fig)[0];
  const Image img = render(fig);
  auto px = [&](double x, double y) { return at(img, int(std::floor(g.x_to_px(x))), int(std::floor(g.y_to_px(y)))); };
  EXPECT_TRUE(dark(px(0.25, 0.75)));              // marker centre
  EXPECT_TRUE(white(px(0.25 + 0.05, 0.75)));     // beyond the 10-px marker
  const Rgb b = px(0.5, 0.15);                    // band: translucent blue
  EXPECT_LT(b.r, 255);
  EXPECT_GT(b.r, 120);
  EXPECT_EQ(b.b, 255);
  const Rgb r = px(0.65, 0.65);                   // polygon ring: red
  EXPECT_EQ(r.r, 255);
  EXPECT_LT(r.g, 10);
  EXPECT_TRUE(white(px(0.75, 0.75)));             // the hole
}

TEST(Render, SameFigureGivesIdenticalPixels) {
  Figure fig = line_figure();
  fig.panels[0].title = "\\Omega t";
  fig.panels[0].series[0].label = "a";
  EXPECT_EQ(render(fig).rgba, render(fig).rgba);
}

TEST(Layout, EqualAspectGivesEqualScales) {
  Figure fig = line_figure();
  fig.panels[0].equal_aspect = true;
  fig.panels[0].xlim.reset();
  fig.panels[0].ylim.reset();
  fig.panels[0].series[0].x = {0, 10};
  fig.panels[0].series[0].y = {0, 1};
  const PanelGeometry g = layout(fig)[0];
  EXPECT_NEAR((g.x1 - g.x0) / g.width_px, (g.y1 - g.y0) / g.height_px, 1e-12);
  EXPECT_LE(g.x0, 0);
  EXPECT_GE(g.x1, 10);
}

TEST(Layout, SharedXPanelsAlignAndShareLimits) {
  Figure fig;
  fig.rows = 3;
  fig.share_x = true;
  for (int p = 0; p < 3; ++p) {
    Axes ax;
    ax.ylabel = p == 1 ? "a much longer label \\theta_G" : "y";
    Series s;
    s.x = {0.0, 100.0 * (p + 1)};
    s.y = {-1.0 * std::pow(100, p), 1.0};
    ax.series.push_back(s);
    fig.panels.push_back(ax);
  }
  const auto geo = layout(fig);
  ASSERT_EQ(geo.size(), 3u);
  for (const auto& g : geo) {
    EXPECT_EQ(g.left_px, geo[0].left_px);
    EXPECT_EQ(g.width_px, geo[0].width_px);
    EXPECT_EQ(g.x0, geo[0].x0);
    EXPECT_EQ(g.x1, geo[0].x1);
  }
  EXPECT_GE(geo[0].x1, 300.0);
  EXPECT_LT(geo[0].top_px + geo[0].height_px, geo[1].top_px);
  // Upper panels carry no x tick labels, so they sit closer than the bottom panel's label space.
  EXPECT_LT(geo[1].top_px - (geo[0].top_px + geo[0].height_px), 40);
}

TEST(Layout, GridOfPanels) {
  Figure fig;
  fig.rows = 2;
  fig.cols = 2;
  for (int p = 0; p < 3; ++p) {
    Axes ax;
    Series s;
    s.x = {0, 1};
    s.y = {0, 1};
    ax.series.push_back(s);
    fig.panels.push_back(ax);
  }
  const auto g = layout(fig);
  ASSERT_EQ(g.size(), 3u);
  EXPECT_EQ(g[0].top_px, g[1].top_px);
  EXPECT_LT(g[0].left_px + g[0].width_px, g[1].left_px);
  EXPECT_EQ(g[2].left_px, g[0].left_px);
  EXPECT_GT(g[2].top_px, g[0].top_px + g[0].height_px);
}

// A figure taller than one band (gl_canvas.hpp, band_rows) is drawn band by band: a vertical
// line through the whole plot area is dark on every row, across the band boundaries, and
// the rows just above and below each boundary agree pixel for pixel away from the line.
TEST(Render, BandsJoinWithoutSeams) {
  Figure fig = line_figure();
  fig.width_px = 800;
  fig.height_px = 1400;  // 3x3 supersampling: 2400 x 4200 samples, several bands
  fig.panels[0].series[0].x = {0.5, 0.5};
  fig.panels[0].series[0].y = {0.0, 1.0};
  const int rows = band_rows(fig.width_px, supersampling_for(fig.width_px, fig.height_px));
  ASSERT_LT(rows, fig.height_px / 2);
  const Image img = render(fig);
  const PanelGeometry g = layout(fig).front();
  const int x = static_cast<int>(std::lround(g.x_to_px(0.5)));
  for (int y = static_cast<int>(g.top_px) + 3; y < static_cast<int>(g.top_px + g.height_px) - 3; ++y)
    EXPECT_GT(count_dark(img, x - 2, y, x + 3, y + 1), 0) << "row " << y;
  for (int b = rows; b < fig.height_px; b += rows)
    for (int xx : {x - 40, x + 40}) {
      const Rgb u = at(img, xx, b - 1), v = at(img, xx, b);
      EXPECT_TRUE(u.r == v.r && u.g == v.g && u.b == v.b) << "boundary " << b << " x " << xx;
    }
}

}  // namespace
}  // namespace imra::plot
