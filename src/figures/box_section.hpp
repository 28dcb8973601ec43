#pragma once
// The thin-walled composite box cross section drawn to scale (Celi 1992
// Fig. 4, Example III): the six patches of structure::thin_walled_box as
// filled polygons, the ply angles (0 deg: horizontal flanges and the outer
// halves of the vertical flanges; Lambda: the inner halves), the elastic axis,
// the dimensions, equal aspect.
#include <optional>
#include <string>

#include "figures/figure_common.hpp"
#include "plot/figure.hpp"
#include "structure/section_geometry.hpp"

namespace imra::figures {

struct BoxSectionData {
  structure::BoxDimensions box;      // in `unit`
  structure::Point2 centre{};        // box centre relative to the elastic axis, in `unit`
  std::optional<double> lambda_deg;  // ply angle of the inner halves; none = symbol only
  std::string unit = "mm";           // label of the length unit
};

// Throws FigureError on impossible dimensions (thin_walled_box's checks).
plot::Figure box_section(const BoxSectionData& d, const FigureOptions& o = {});

// Fill colours: material 0 (0 deg plies) and material 1 (Lambda plies).
plot::Color box_fill(int material);

}  // namespace imra::figures
