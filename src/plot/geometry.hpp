// 2-D geometry in raster pixels: clipping, dash patterns, stroking polylines into
// triangles and marker shapes. Pure functions, no GL.
#pragma once

#include <vector>

#include "plot/figure.hpp"

namespace imra::plot {

struct Vec2 {
  double x, y;
};

struct Rect {
  double x0, y0, x1, y1;  // x0 < x1, y0 < y1 (y grows downwards)
};

// Flat triangle list: x, y per vertex, three vertices per triangle.
using Triangles = std::vector<float>;

// Parts of a polyline inside `r` (Liang-Barsky per segment, consecutive parts merged).
std::vector<std::vector<Vec2>> clip_polyline(const std::vector<Vec2>& line, const Rect& r);

// Polygon clipped to `r` (Sutherland-Hodgman); may be empty.
std::vector<Vec2> clip_polygon(const std::vector<Vec2>& poly, const Rect& r);

// Thins a dense polyline without visible change: every run of consecutive points
// inside one column of `column_width` px is replaced by its first, lowest, highest
// and last points (in their original order).
std::vector<Vec2> reduce_dense(const std::vector<Vec2>& line, double column_width);

// Dash pattern as alternating on/off lengths in pixels; empty = solid.
std::vector<double> dash_pattern(LineStyle style, double line_width);

// Splits a polyline into its "on" pieces. An "on" length of 0 gives a single-point piece (a dot).
std::vector<std::vector<Vec2>> apply_dashes(const std::vector<Vec2>& line, const std::vector<double>& pattern);

enum class Cap { Butt, Round };

// Appends triangles covering a stroke of the given width (round joins); a single point gives a dot.
void stroke_polyline(const std::vector<Vec2>& line, double width, bool closed, Cap cap, Triangles& out);

// Appends a filled disc.
void fill_disc(Vec2 c, double radius, Triangles& out);

// Appends a convex polygon as a triangle fan.
void fill_convex(const std::vector<Vec2>& poly, Triangles& out);

// Appends the triangles of one marker of overall size `size` centred on `c`.
void marker_triangles(Marker m, Vec2 c, double size, double line_width, Triangles& out);

}  // namespace imra::plot
