// Tessellation of data layers into triangles and their submission to the canvas.
#include "plot/series_painter.hpp"

#include <algorithm>

#include "plot/style.hpp"

namespace imra::plot {

std::vector<Vec2> to_pixels(const PanelGeometry& g, const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<Vec2> out(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) out[i] = {g.x_to_px(x[i]), g.y_to_px(y[i])};
  return out;
}

Rect plot_rect(const PanelGeometry& g, double margin) {
  return {g.left_px - margin, g.top_px - margin, g.left_px + g.width_px + margin, g.top_px + g.height_px + margin};
}

Color series_color(const Axes& ax, std::size_t index) {
  const Series& s = ax.series[index];
  if (s.color) return *s.color;
  std::size_t automatic = 0;  // the cycle advances only over series without their own colour
  for (std::size_t j = 0; j < index; ++j) automatic += !ax.series[j].color.has_value();
  return style::cycle_color(automatic);
}

void draw_line(GlCanvas& canvas, const std::vector<Vec2>& pts, LineStyle ls, double width, Color c,
               const Rect& clip) {
  if (ls == LineStyle::None || width <= 0 || pts.size() < 2) return;
  const auto pattern = dash_pattern(ls, width);
  Triangles tris;
  const std::vector<Vec2> thin = reduce_dense(pts, 1.0 / canvas.scale());  // one column per sample
  for (const auto& part : clip_polyline(thin, clip))
    for (const auto& piece : apply_dashes(part, pattern)) stroke_polyline(piece, width, false, Cap::Butt, tris);
  canvas.fill(tris, c);
}

void draw_markers(GlCanvas& canvas, const std::vector<Vec2>& pts, Marker m, double size, double lw, Color c,
                  const Rect& clip) {
  if (m == Marker::None || size <= 0) return;
  // Markers stay visible on thick lines; the strokes of x and + stay thinner than the marker.
  size = std::max(size, 2.5 * lw);
  const double stroke = std::clamp(lw, 1.2, std::max(1.2, size / 4));
  Triangles tris;
  for (const Vec2& p : pts)
    if (p.x >= clip.x0 && p.x <= clip.x1 && p.y >= clip.y0 && p.y <= clip.y1)
      marker_triangles(m, p, size, stroke, tris);
  canvas.fill(tris, c);
}

void draw_band(GlCanvas& canvas, const std::vector<Vec2>& low, const std::vector<Vec2>& high, Color c,
               const Rect& clip) {
  Triangles tris;
  for (std::size_t i = 0; i + 1 < low.size(); ++i) {
    const auto quad = clip_polygon({high[i], high[i + 1], low[i + 1], low[i]}, clip);
    fill_convex(quad, tris);
  }
  c.a *= style::kBandAlpha;
  canvas.fill(tris, c);
}

void draw_polygon(GlCanvas& canvas, const std::vector<Vec2>& pts, const Polygon& poly, const Rect& clip) {
  if (poly.fill) canvas.fill_even_odd(clip_polygon(pts, clip), *poly.fill);
  if (poly.edge_width <= 0) return;
  std::vector<Vec2> ring = pts;
  ring.push_back(pts.front());
  const auto parts = clip_polyline(ring, clip);
  Triangles tris;
  const bool whole = parts.size() == 1 && parts[0].size() == ring.size();
  for (const auto& part : parts) stroke_polyline(part, poly.edge_width, whole, Cap::Butt, tris);
  canvas.fill(tris, poly.edge);
}

}  // namespace imra::plot
