// render() and layout(): lays the figure out, draws every panel's geometry with
// GL (grid, polygons, bands, reference lines, series, frame, ticks, legend),
// downsamples, then composites all text with FreeType.
#include <cmath>

#include <algorithm>

#include "plot/figure.hpp"
#include "plot/gl_canvas.hpp"
#include "plot/layout.hpp"
#include "plot/legend.hpp"
#include "plot/series_painter.hpp"
#include "plot/style.hpp"

namespace imra::plot {
namespace {

using namespace style;

constexpr double kClipMargin = 40;  // geometry is clipped this far outside the plot area, then scissored

bool inside_limits(double v, double lo, double hi) {
  const double tol = 1e-9 * std::abs(hi - lo);
  return v > lo + tol && v < hi - tol;
}

// A reference line outside explicit limits is not drawn.
bool ref_line_visible(const RefLine& r, const PanelGeometry& g) {
  const Rect box = plot_rect(g);
  if (r.kind == RefLine::Horizontal) {
    const double y = g.y_to_px(r.value);
    return y >= box.y0 && y <= box.y1;
  }
  const double x = g.x_to_px(r.value);
  return x >= box.x0 && x <= box.x1;
}

void draw_grid(GlCanvas& canvas, const PanelPlan& pp) {
  const PanelGeometry& g = pp.geo;
  for (double v : pp.xticks.major) {
    if (!inside_limits(v, g.x0, g.x1)) continue;
    const int c = tick_pixel(g.x_to_px(v), g.left_px, g.width_px);
    canvas.fill_rect(c, g.top_px, c + 1, g.top_px + g.height_px, kGrid);
  }
  for (double v : pp.yticks.major) {
    if (!inside_limits(v, g.y0, g.y1)) continue;
    const int r = tick_pixel(g.y_to_px(v), g.top_px, g.height_px);
    canvas.fill_rect(g.left_px, r, g.left_px + g.width_px, r + 1, kGrid);
  }
}

// Axes box (1 px just outside the plot area) and inward ticks on all four sides.
void draw_frame(GlCanvas& canvas, const PanelPlan& pp) {
  const PanelGeometry& g = pp.geo;
  const double L = g.left_px, T = g.top_px, R = g.left_px + g.width_px, B = g.top_px + g.height_px;
  canvas.fill_rect(L - 1, T - 1, R + 1, T, kFrame);
  canvas.fill_rect(L - 1, B, R + 1, B + 1, kFrame);
  canvas.fill_rect(L - 1, T, L, B, kFrame);
  canvas.fill_rect(R, T, R + 1, B, kFrame);
  auto xticks = [&](const std::vector<double>& values, int len) {
    for (double v : values) {
      const int c = tick_pixel(g.x_to_px(v), L, g.width_px);
      canvas.fill_rect(c, B - len, c + 1, B, kFrame);
      canvas.fill_rect(c, T, c + 1, T + len, kFrame);
    }
  };
  auto yticks = [&](const std::vector<double>& values, int len) {
    for (double v : values) {
      const int r = tick_pixel(g.y_to_px(v), T, g.height_px);
      canvas.fill_rect(L, r, L + len, r + 1, kFrame);
      canvas.fill_rect(R - len, r, R, r + 1, kFrame);
    }
  };
  xticks(pp.xticks.major, kTickLength);
  xticks(pp.xticks.minor, kMinorTickLength);
  yticks(pp.yticks.major, kTickLength);
  yticks(pp.yticks.minor, kMinorTickLength);
}

void draw_data(GlCanvas& canvas, const Axes& ax, const PanelGeometry& g) {
  const Rect clip = plot_rect(g, kClipMargin);
  for (const auto& poly : ax.polygons) draw_polygon(canvas, to_pixels(g, poly.x, poly.y), poly, clip);
  for (std::size_t i = 0; i < ax.series.size(); ++i) {
    const Series& s = ax.series[i];
    if (!s.band_low.empty())
      draw_band(canvas, to_pixels(g, s.x, s.band_low), to_pixels(g, s.x, s.band_high), series_color(ax, i), clip);
  }
  for (const auto& r : ax.ref_lines) {
    if (!ref_line_visible(r, g)) continue;
    const Rect box = plot_rect(g);
    // 1-px reference lines sit on the centre of the pixel the value falls in, like ticks and grid.
    std::vector<Vec2> pts;
    if (r.kind == RefLine::Horizontal) {
      const double y = tick_pixel(g.y_to_px(r.value), g.top_px, g.height_px) + 0.5;
      pts = {{box.x0, y}, {box.x1, y}};
    } else {
      const double x = tick_pixel(g.x_to_px(r.value), g.left_px, g.width_px) + 0.5;
      pts = {{x, box.y0}, {x, box.y1}};
    }
    draw_line(canvas, pts, r.style, 1.0, r.color, clip);
  }
  for (std::size_t i = 0; i < ax.series.size(); ++i) {
    const Series& s = ax.series[i];
    draw_line(canvas, to_pixels(g, s.x, s.y), s.line, s.line_width, series_color(ax, i), clip);
  }
  for (std::size_t i = 0; i < ax.series.size(); ++i) {
    const Series& s = ax.series[i];
    draw_markers(canvas, to_pixels(g, s.x, s.y), s.marker, s.marker_size, s.line_width, series_color(ax, i), clip);
  }
}

// Texts that belong to the data area: reference-line labels and free texts.
void data_labels(const Axes& ax, const PanelGeometry& g, TextRenderer& text, std::vector<LabelPlan>& out) {
  const Rect box = plot_rect(g);
  for (const auto& r : ax.ref_lines) {
    if (r.label.empty() || !ref_line_visible(r, g)) continue;
    if (r.kind == RefLine::Horizontal)
      out.push_back({text.shape(r.label, kRefLabelPt), box.x1 - 5, g.y_to_px(r.value) - 3, HAlign::Right,
                     VAlign::Bottom, false, r.color});
    else
      out.push_back({text.shape(r.label, kRefLabelPt), g.x_to_px(r.value) + 4, box.y0 + 4, HAlign::Left,
                     VAlign::Top, false, r.color});
  }
  for (const auto& t : ax.texts)
    out.push_back({text.shape(t.text, t.size_pt), g.x_to_px(t.x), g.y_to_px(t.y), HAlign::Left, VAlign::Center,
                   false, t.color});
}

}  // namespace

std::vector<PanelGeometry> layout(const Figure& fig) {
  TextRenderer text(font_dir());
  const FigurePlan plan = plan_figure(fig, text);
  std::vector<PanelGeometry> out;
  for (const auto& p : plan.panels) out.push_back(p.geo);
  return out;
}

Image render(const Figure& fig) {
  TextRenderer text(font_dir());
  const FigurePlan plan = plan_figure(fig, text);
  std::vector<LabelPlan> labels = plan.labels;
  std::vector<LegendPlan> legends;
  for (std::size_t p = 0; p < plan.panels.size(); ++p) {
    const PanelPlan& pp = plan.panels[p];
    labels.insert(labels.end(), pp.labels.begin(), pp.labels.end());
    data_labels(fig.panels[p], pp.geo, text, labels);
    legends.push_back(plan_legend(fig.panels[p], pp.geo, text));
    legend_labels(legends.back(), labels);
  }

  // Drawn band by band (gl_canvas.hpp): each band's supersampled raster is at most
  // kBandPixels samples, so the peak memory does not grow with the figure's size.
  Image img;
  img.width = fig.width_px;
  img.height = fig.height_px;
  img.rgba.assign(static_cast<std::size_t>(img.width) * img.height * 4, 255);
  const int scale = supersampling_for(fig.width_px, fig.height_px);
  const int rows = band_rows(fig.width_px, scale);
  for (int top = 0; top < fig.height_px; top += rows) {
    GlCanvas canvas(fig.width_px, fig.height_px, scale, top, std::min(fig.height_px, top + rows));
    for (std::size_t p = 0; p < plan.panels.size(); ++p) {
      const Axes& ax = fig.panels[p];
      const PanelPlan& pp = plan.panels[p];
      canvas.set_clip(plot_rect(pp.geo));
      if (ax.grid) draw_grid(canvas, pp);
      draw_data(canvas, ax, pp.geo);
      canvas.set_clip(std::nullopt);
      draw_frame(canvas, pp);
      draw_legend(canvas, ax, legends[p]);
    }
    canvas.finish_into(img);
  }
  for (const auto& l : labels) text.draw(img, l.block, l.x, l.y, l.h, l.v, l.color, l.rotated);
  return img;
}

}  // namespace imra::plot
