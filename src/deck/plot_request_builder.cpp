#include "deck/plot_request_builder.hpp"

namespace imra::deck {

void build_plot_requests(const Deck& /*deck*/, model::AnalysisCase& /*analysis*/, Diagnostics& /*diag*/) {}

}  // namespace imra::deck
