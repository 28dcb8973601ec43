#include "deck/plot_cards.hpp"

namespace imra::deck {

void declare_plot_cards(std::vector<CardSpec>& /*registry*/) {}

}  // namespace imra::deck
