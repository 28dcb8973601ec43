// Validation of a Figure before anything is drawn, and the data extents that
// feed the automatic axis limits.
#pragma once

#include "plot/figure.hpp"

namespace imra::plot {

// Throws Error naming the panel, item and index of the first problem found:
// no panels, bad grid or size, empty or mismatched series, non-finite values,
// non-positive values on a log axis, invalid limits.
void validate_figure(const Figure& fig);

struct Extent {
  double lo = 0, hi = 0;
  bool any = false;
  void add(double v);
  void add(const Extent& e);
};

// Extent along x (x_axis = true) or y of everything in the panel that has data
// coordinates: series (with bands), polygons and reference lines (texts do not count).
Extent data_extent(const Axes& axes, bool x_axis);

// "panel 2 (\"Flap\")" for messages.
std::string panel_name(const Axes& axes, std::size_t index);

}  // namespace imra::plot
