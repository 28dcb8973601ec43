#pragma once
// STRUCT, SECTION, COMPMAT, SHEARTB and STATIC cards -> the analysis case's
// structural options and static load cases, with their cross-card checks.
#include "deck/deck_checker.hpp"
#include "deck/nondimensionalizer.hpp"
#include "model/analysis_case.hpp"

namespace imra::deck {

void build_structural_options(const Deck& deck, const Nondimensionalizer& nd, model::AnalysisCase& analysis,
                              Diagnostics& diag);

}  // namespace imra::deck
