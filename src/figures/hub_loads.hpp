#pragma once
// Vibratory hub loads (HUBLOAD): the blade's root forces and moments against azimuth (two
// panels, rotating frame, per blade) and a bar chart of the amplitudes of the rotor's pN/rev
// hub loads per component, from the "hub_loads" member of a results file
// (doc/theory/vibratory-hub-loads.md).
#include <nlohmann/json.hpp>
#include <string>

#include "figures/figure_common.hpp"
#include "plot/figure.hpp"

namespace imra::figures {

// Throws FigureError (naming `what`) when the results have no or a malformed "hub_loads".
plot::Figure hub_loads_figure(const nlohmann::json& results, const FigureOptions& o, const std::string& what);

}  // namespace imra::figures
