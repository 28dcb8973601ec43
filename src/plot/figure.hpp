// Public interface of the off-screen plotting layer: a Figure is plain data
// (panels of series, reference lines, polygons and texts); render() turns it
// into an RGBA image, render_png() writes it to a PNG file atomically.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "plot/error.hpp"
#include "plot/image.hpp"

namespace imra::plot {

// Colour with straight (non-premultiplied) alpha, components in [0, 1].
struct Color {
  float r, g, b, a = 1.f;
};

enum class LineStyle { Solid, Dashed, Dotted, DashDot, None };
enum class Marker { None, Circle, Square, Triangle, Diamond, Cross, Plus };

// One curve. Labels and all other strings accept the markup described in
// plot/markup.hpp (\psi, \theta_G, x^{2}, $...$ italic math, ...).
struct Series {
  std::string label{};  // legend text; empty = not in legend
  std::vector<double> x{}, y{};
  LineStyle line = LineStyle::Solid;
  Marker marker = Marker::None;
  std::optional<Color> color{};  // default: next colour of a colour-blind-safe cycle
  double line_width = 1.5;     // px at the 100 dpi scale
  std::vector<double> band_low{}, band_high{};  // optional filled band, same size as x
  double marker_size = 7.0;    // px, overall marker diameter
};

// Full-width horizontal or full-height vertical line at a data value.
struct RefLine {
  enum Kind { Horizontal, Vertical } kind;
  double value;
  LineStyle style;
  std::string label{};  // drawn beside the line inside the plot area; empty = none
  Color color{0.25f, 0.25f, 0.25f};
};

// Closed polygon in data coordinates, filled with the even-odd rule
// (a hole can be cut by walking the outer ring, then the inner ring).
struct Polygon {
  std::vector<double> x{}, y{};
  std::optional<Color> fill{};  // none = outline only
  Color edge{0, 0, 0};
  double edge_width = 1.0;  // px; 0 = no outline
};

// Text anchored at a data point: left edge at x, vertically centred on y.
struct Text {
  double x, y;
  std::string text{};
  double size_pt = 10;
  Color color{0, 0, 0};
};

struct Axes {
  std::string title{}, xlabel{}, ylabel{};
  bool xlog = false, ylog = false, grid = true, equal_aspect = false;
  std::optional<std::pair<double, double>> xlim{}, ylim{};  // default: nice limits from data
  enum class Legend { Best, UpperRight, UpperLeft, LowerRight, LowerLeft, None } legend = Legend::Best;
  std::vector<Series> series{};
  std::vector<RefLine> ref_lines{};
  std::vector<Polygon> polygons{};
  std::vector<Text> texts{};
  // Explicit major tick positions (e.g. 0, 90, ..., 360 for azimuth); empty = automatic.
  std::vector<double> xticks{}, yticks{};
};

struct Figure {
  int width_px = 1000, height_px = 700;
  int rows = 1, cols = 1;  // panel grid, row-major; stacked = cols 1
  std::string title{};
  std::vector<Axes> panels{};
  bool share_x = false;  // panels share x limits; only the bottom row labels x
};

// Written as PNG tEXt chunks (iTXt when a value is not plain ASCII), in order.
struct PngMetadata {
  std::vector<std::pair<std::string, std::string>> text{};
};

// Plot-area box of one panel in image pixels (the 1-px axes box lines are the
// rows/columns just outside it) and the data limits mapped onto its edges.
struct PanelGeometry {
  double left_px, top_px, width_px, height_px;
  double x0, x1, y0, y1;
  bool xlog, ylog;
  // Image x coordinate (pixel edges, not centres) of a data x value; same for y.
  double x_to_px(double x) const;
  double y_to_px(double y) const;
};

// Renders the figure and writes it atomically (temporary file in the same
// folder, then std::rename). On failure throws Error and leaves `path` as it was.
void render_png(const Figure& fig, const std::string& path, const PngMetadata& meta = {});

// Renders the figure to memory.
Image render(const Figure& fig);

// Plot-area geometry and final data limits of each panel, as render() uses them.
std::vector<PanelGeometry> layout(const Figure& fig);

// Folder holding DejaVuSans.ttf and DejaVuSans-Oblique.ttf. Order of choice:
// the value set here (empty string = unset), else $IMRA_FONT_DIR, else
// /usr/share/fonts/truetype/dejavu.
void set_font_dir(const std::string& dir);
std::string font_dir();

}  // namespace imra::plot
