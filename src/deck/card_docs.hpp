#pragma once
// Documentation generated from the card registry: the text printed by
// `imra cards`, doc/deck-reference.md, and the commented deck template.
#include <string>

namespace imra::deck {

std::string cards_text();
std::string cards_markdown();
std::string deck_template();

}  // namespace imra::deck
