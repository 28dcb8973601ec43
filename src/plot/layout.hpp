// Figure layout: panel grid, margins sized from the measured tick and axis
// labels (aligned along rows and columns), final axis limits and ticks, and the
// positions of all axis texts.
#pragma once

#include <vector>

#include "plot/figure.hpp"
#include "plot/text_renderer.hpp"
#include "plot/ticks.hpp"

namespace imra::plot {

// A piece of text to composite after the GL pass.
struct LabelPlan {
  TextBlock block;
  double x, y;
  HAlign h;
  VAlign v;
  bool rotated = false;
  Color color{0, 0, 0};
};

struct PanelPlan {
  PanelGeometry geo;
  AxisTicks xticks, yticks;
  std::vector<LabelPlan> labels;  // tick labels, axis labels, title, multipliers
};

struct FigurePlan {
  std::vector<PanelPlan> panels;
  std::vector<LabelPlan> labels;  // figure title
};

// Validates the figure and lays it out. Throws Error.
FigurePlan plan_figure(const Figure& fig, TextRenderer& text);

// Pixel column (or row) of the 1-px line drawn for a tick at image coordinate p
// inside a box spanning [start, start + length).
int tick_pixel(double p, double start, double length);

}  // namespace imra::plot
