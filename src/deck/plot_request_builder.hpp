#pragma once
// PLOT cards of a deck become model::PlotRequest objects of the analysis case.
#include "deck/deck_checker.hpp"
#include "model/analysis_case.hpp"

namespace imra::deck {

void build_plot_requests(const Deck& deck, model::AnalysisCase& analysis, Diagnostics& diag);

}  // namespace imra::deck
