// Legend planning and drawing.
#include "plot/legend.hpp"

#include <algorithm>
#include <cmath>

#include "plot/series_painter.hpp"
#include "plot/style.hpp"

namespace imra::plot {
namespace {

constexpr double kPad = 7;        // inside the legend frame
constexpr double kSample = 30;    // length of the line sample
constexpr double kGap = 7;        // sample to text
constexpr double kInset = 9;      // legend frame to plot-area edge
constexpr Color kLegendFrame{0.45f, 0.45f, 0.45f};
constexpr Color kLegendFill{1, 1, 1, 0.9f};

// Points along every series and polygon edge, at most ~4 px apart: what a legend should not hide.
std::vector<Vec2> data_samples(const Axes& ax, const PanelGeometry& g) {
  std::vector<Vec2> out;
  auto add_line = [&](const std::vector<Vec2>& pts) {
    for (std::size_t i = 0; i < pts.size(); ++i) {
      out.push_back(pts[i]);
      if (i + 1 == pts.size()) break;
      const double len = std::hypot(pts[i + 1].x - pts[i].x, pts[i + 1].y - pts[i].y);
      const int n = std::min(200, static_cast<int>(len / 4));
      for (int k = 1; k < n; ++k) {
        const double t = double(k) / n;
        out.push_back({pts[i].x + t * (pts[i + 1].x - pts[i].x), pts[i].y + t * (pts[i + 1].y - pts[i].y)});
      }
    }
  };
  for (const auto& s : ax.series) {
    const auto pts = to_pixels(g, s.x, s.y);
    if (s.line != LineStyle::None) add_line(pts);
    else out.insert(out.end(), pts.begin(), pts.end());
    if (!s.band_low.empty()) {
      add_line(to_pixels(g, s.x, s.band_low));
      add_line(to_pixels(g, s.x, s.band_high));
    }
  }
  for (const auto& p : ax.polygons) {
    auto pts = to_pixels(g, p.x, p.y);
    pts.push_back(pts.front());
    add_line(pts);
  }
  return out;
}

}  // namespace

LegendPlan plan_legend(const Axes& ax, const PanelGeometry& g, TextRenderer& text) {
  LegendPlan lp;
  if (ax.legend == Axes::Legend::None) return lp;
  double label_w = 0, row_h = 0;
  for (std::size_t i = 0; i < ax.series.size(); ++i) {
    const Series& s = ax.series[i];
    if (s.label.empty()) continue;
    LegendEntry e{i, series_color(ax, i), text.shape(s.label, style::kLegendPt), 0};
    label_w = std::max(label_w, e.label.width);
    row_h = std::max({row_h, e.label.height() + 4, s.marker != Marker::None ? s.marker_size + 3 : 0.0});
    lp.entries.push_back(std::move(e));
  }
  if (lp.entries.empty()) return lp;
  row_h = std::ceil(row_h);
  const double w = std::ceil(kPad + kSample + kGap + label_w + kPad);
  const double h = std::ceil(2 * kPad - 4 + row_h * lp.entries.size());
  const Rect area = plot_rect(g);
  if (w + 2 * kInset > area.x1 - area.x0 || h + 2 * kInset > area.y1 - area.y0) return lp;  // no room

  const double L = area.x0 + kInset, R = area.x1 - kInset - w, T = area.y0 + kInset, B = area.y1 - kInset - h;
  const double CX = std::round((area.x0 + area.x1 - w) / 2), CY = std::round((area.y0 + area.y1 - h) / 2);
  struct Candidate {
    Axes::Legend kind;
    double x, y;
  };
  const Candidate corners[] = {{Axes::Legend::UpperRight, R, T}, {Axes::Legend::UpperLeft, L, T},
                               {Axes::Legend::LowerLeft, L, B},  {Axes::Legend::LowerRight, R, B},
                               {Axes::Legend::Best, CX, T},      {Axes::Legend::Best, CX, B},
                               {Axes::Legend::Best, R, CY},      {Axes::Legend::Best, L, CY}};
  double x = R, y = T;
  if (ax.legend == Axes::Legend::Best) {
    const auto samples = data_samples(ax, g);
    long best = -1;
    for (const auto& c : corners) {
      long hits = 0;
      for (const Vec2& p : samples)
        if (p.x >= c.x - 3 && p.x <= c.x + w + 3 && p.y >= c.y - 3 && p.y <= c.y + h + 3) ++hits;
      if (best < 0 || hits < best) {
        best = hits;
        x = c.x;
        y = c.y;
      }
    }
  } else {
    for (const auto& c : corners)
      if (c.kind == ax.legend) {
        x = c.x;
        y = c.y;
        break;
      }
  }
  x = std::round(x);
  y = std::round(y);
  lp.visible = true;
  lp.box = {x, y, x + w, y + h};
  lp.sample_x0 = x + kPad;
  lp.sample_x1 = x + kPad + kSample;
  lp.text_x = lp.sample_x1 + kGap;
  // Row centres on pixel centres so 1-px-ish sample lines stay crisp.
  for (std::size_t k = 0; k < lp.entries.size(); ++k)
    lp.entries[k].row_y = std::floor(y + kPad - 2 + row_h * (k + 0.5)) + 0.5;
  return lp;
}

void draw_legend(GlCanvas& canvas, const Axes& ax, const LegendPlan& lp) {
  if (!lp.visible) return;
  const Rect& b = lp.box;
  canvas.fill_rect(b.x0, b.y0, b.x1, b.y1, kLegendFill);
  canvas.fill_rect(b.x0, b.y0, b.x1, b.y0 + 1, kLegendFrame);
  canvas.fill_rect(b.x0, b.y1 - 1, b.x1, b.y1, kLegendFrame);
  canvas.fill_rect(b.x0, b.y0 + 1, b.x0 + 1, b.y1 - 1, kLegendFrame);
  canvas.fill_rect(b.x1 - 1, b.y0 + 1, b.x1, b.y1 - 1, kLegendFrame);
  const Rect clip = b;
  for (const auto& e : lp.entries) {
    const Series& s = ax.series[e.series];
    const double y = e.row_y;
    if (!s.band_low.empty()) {
      Color band = e.color;
      band.a *= style::kBandAlpha;
      canvas.fill_rect(lp.sample_x0, std::round(y - 5), lp.sample_x1, std::round(y + 5), band);
    }
    draw_line(canvas, {{lp.sample_x0, y}, {lp.sample_x1, y}}, s.line, s.line_width, e.color, clip);
    draw_markers(canvas, {{(lp.sample_x0 + lp.sample_x1) / 2, y}}, s.marker, s.marker_size, s.line_width, e.color,
                 clip);
  }
}

void legend_labels(const LegendPlan& lp, std::vector<LabelPlan>& out) {
  if (!lp.visible) return;
  for (const auto& e : lp.entries) out.push_back({e.label, lp.text_x, e.row_y, HAlign::Left, VAlign::Center});
}

}  // namespace imra::plot
