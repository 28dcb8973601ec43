#pragma once
// Fan (Campbell) diagram from a results file: the fan_plot curves (frequency
// per nominal rev against Omega/Omega_0), the n/rev lines and a marker at the
// nominal speed; modes labelled "1st flap", "2nd lag", ...
#include <nlohmann/json.hpp>
#include <string>

#include "figures/figure_common.hpp"
#include "plot/figure.hpp"

namespace imra::figures {

// Throws FigureError when the results have no fan_plot or no curve to draw
// (`what` names the results file in messages).
plot::Figure fan_diagram(const nlohmann::json& results, const FigureOptions& o = {},
                         const std::string& what = "results");

// The n/rev lines drawn for panel limits [x0, x1] x [y0, y1]: 1, 2, ... (every
// k-th when more than 12 would reach the top by the nominal speed).
std::vector<int> n_per_rev_lines(double x1, double y1);

}  // namespace imra::figures
