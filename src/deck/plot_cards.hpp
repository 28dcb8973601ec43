#pragma once
// Declarations of the cards that request figures (PLOT in a deck) and of the
// cards of figure specification files (plots/*.spec, read by `imra plot`).
// They live in the one registry: card_registry() calls this.
#include <vector>

#include "deck/card_registry.hpp"

namespace imra::deck {

void declare_plot_cards(std::vector<CardSpec>& registry);

}  // namespace imra::deck
