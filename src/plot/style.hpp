// The house style: font sizes, spacings, line weights and the colour cycle.
// Sizes in px are for the 100 dpi raster of Figure::width_px x height_px.
#pragma once

#include <cstddef>

#include "plot/figure.hpp"

namespace imra::plot::style {

constexpr double kTickLabelPt = 10.5;
constexpr double kAxisLabelPt = 11.5;
constexpr double kPanelTitlePt = 12;
constexpr double kFigureTitlePt = 13.5;
constexpr double kLegendPt = 10;
constexpr double kMultiplierPt = 9.5;
constexpr double kRefLabelPt = 9.5;

constexpr int kOuterPad = 10;       // free space along the image border
constexpr int kTickLength = 6;      // major ticks, drawn inward on all four sides
constexpr int kMinorTickLength = 3;
constexpr int kTickLabelGap = 5;    // box line to tick label
constexpr int kAxisLabelGap = 7;    // tick labels to axis label
constexpr int kTitleGap = 8;        // panel title to box
constexpr int kStackGap = 10;       // between panels stacked with a shared x axis

constexpr Color kFrame{0, 0, 0};
constexpr Color kGrid{0.87f, 0.87f, 0.87f};
constexpr Color kText{0, 0, 0};
constexpr float kBandAlpha = 0.22f;

// Okabe-Ito colour-blind-safe palette, ordered for contrast on white.
Color cycle_color(std::size_t index);

}  // namespace imra::plot::style
