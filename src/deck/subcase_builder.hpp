#pragma once
// SUBCASE and CPUTIME cards -> the analysis case's subcases and its timing request: the deck's structural options with
// each subcase's fields set, with the cross-card checks (doc/deck-reference.md, SUBCASE).
#include "deck/deck_checker.hpp"
#include "model/analysis_case.hpp"

namespace imra::deck {

inline constexpr int kMaxSubcases = 20;

// After build_structural_options and build_forward_flight (needs ac.structure, ac.forward).
void build_subcases(const Deck& deck, model::AnalysisCase& analysis, Diagnostics& diag);

// Whether a SUBCASE card asks for the tabulated shear law (the SHEARTB cards are then used).
bool subcase_uses_shear_table(const Deck& deck);
// Whether a SUBCASE card turns warping on (SECTION BETA is then used).
bool subcase_uses_warping(const Deck& deck);

}  // namespace imra::deck
