// Legend: entry list, size, placement (explicit corner or "best" = the
// candidate position covering the fewest data samples) and drawing.
#pragma once

#include <vector>

#include "plot/gl_canvas.hpp"
#include "plot/layout.hpp"

namespace imra::plot {

struct LegendEntry {
  std::size_t series;  // index into Axes::series
  Color color;
  TextBlock label;
  double row_y;        // centre line of the row, image px
};

struct LegendPlan {
  bool visible = false;
  Rect box{};             // integer pixel box (frame drawn on its outermost pixels)
  double sample_x0 = 0, sample_x1 = 0, text_x = 0;
  std::vector<LegendEntry> entries;
};

LegendPlan plan_legend(const Axes& ax, const PanelGeometry& g, TextRenderer& text);

// GL part: box, line/marker/band samples.
void draw_legend(GlCanvas& canvas, const Axes& ax, const LegendPlan& lp);

// Text part, composited after the GL pass.
void legend_labels(const LegendPlan& lp, std::vector<LabelPlan>& out);

}  // namespace imra::plot
