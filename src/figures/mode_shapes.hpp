#pragma once
// Shapes of the coupled rotating modes from a results file (modes[].shape:
// x, v, w, phi at the nodes): three stacked panels, lag v, flap w and torsion
// phi against x/R, one line per mode of the modal basis (or every mode). Each
// mode is scaled for display so that max(|v|, |w|, |phi|) over the span is 1,
// with the sign that makes that largest component positive.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "figures/figure_common.hpp"
#include "plot/figure.hpp"

namespace imra::figures {

struct ModeShape {
  std::string label, kind;  // "FLAP1", "flap"
  double frequency_per_rev = 0;
  std::vector<double> x, v, w, phi;  // as in the results (unit generalised mass)
};

// Modes of the results file: the modal basis (or every reported mode).
std::vector<ModeShape> read_mode_shapes(const nlohmann::json& results, bool all_modes, const std::string& what);
// Scales v, w, phi of one mode by 1 / max(|v|, |w|, |phi|), sign chosen so the largest entry is positive.
// Throws FigureError on an all-zero or non-finite shape.
ModeShape normalised(const ModeShape& m);

plot::Figure mode_shapes(const nlohmann::json& results, const FigureOptions& o = {},
                         const std::string& what = "results");

}  // namespace imra::figures
