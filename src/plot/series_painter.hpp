// Draws the data layers of a panel with a GlCanvas: styled lines, markers,
// tolerance bands, polygons and reference lines (all clipped to the plot area).
#pragma once

#include <vector>

#include "plot/figure.hpp"
#include "plot/geometry.hpp"
#include "plot/gl_canvas.hpp"

namespace imra::plot {

// Data points mapped to image pixels.
std::vector<Vec2> to_pixels(const PanelGeometry& g, const std::vector<double>& x, const std::vector<double>& y);

// Plot area of a panel, and the same grown by `margin` px (clip window for geometry).
Rect plot_rect(const PanelGeometry& g, double margin = 0);

// Resolved colour of series `index` of a panel: its own, else the next colour of the
// cycle (counting only the panel's series without an explicit colour).
Color series_color(const Axes& ax, std::size_t index);

void draw_line(GlCanvas& canvas, const std::vector<Vec2>& pts, LineStyle style, double width, Color c,
               const Rect& clip);
void draw_markers(GlCanvas& canvas, const std::vector<Vec2>& pts, Marker m, double size, double line_width, Color c,
                  const Rect& clip);
void draw_band(GlCanvas& canvas, const std::vector<Vec2>& low, const std::vector<Vec2>& high, Color c,
               const Rect& clip);
void draw_polygon(GlCanvas& canvas, const std::vector<Vec2>& pts, const Polygon& poly, const Rect& clip);

}  // namespace imra::plot
