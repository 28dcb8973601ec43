#pragma once
// Builds the model objects from a checked deck: cross-card checks (station
// order and coverage, RHO vs LOCK, NONDIM scales), nondimensionalisation.
// This is the only place where deck cards become model objects.
#include <optional>

#include "deck/deck_checker.hpp"
#include "model/analysis_case.hpp"

namespace imra::deck {

std::optional<model::AnalysisCase> build_analysis_case(const Deck& deck, Diagnostics& diag);

}  // namespace imra::deck
