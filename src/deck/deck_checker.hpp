#pragma once
// Checks card records against the registry and produces typed, unit-converted
// cards. Every problem is reported; a deck with errors produces no model.
#include <string>
#include <string_view>
#include <vector>

#include "deck/card_registry.hpp"
#include "deck/deck_reader.hpp"
#include "deck/diagnostics.hpp"
#include "deck/units.hpp"

namespace imra::deck {

struct FieldValue {
  const FieldSpec* spec = nullptr;
  bool given = false;       // written in the deck (false: default, or blank optional)
  bool defaulted = false;   // value comes from the registry default
  double number = 0.0;      // converted: SI for dimensional decks (radians for angles)
  std::string text;         // as written (or the default text); upper case for choices
  SourceLocation where;
  int width = 1;
  int field_no = 0, continuation = 0;
  bool has_value() const { return given || defaulted; }
};

struct Card {
  const CardSpec* spec = nullptr;
  SourceLocation where;
  std::string free_text;
  std::vector<FieldValue> values;  // one per declared field

  const FieldValue& operator[](std::string_view field) const;
  bool has(std::string_view field) const { return (*this)[field].has_value(); }
  double real(std::string_view field) const { return (*this)[field].number; }
  long integer(std::string_view field) const { return static_cast<long>((*this)[field].number); }
  const std::string& text(std::string_view field) const { return (*this)[field].text; }
  // "BLSTA field 4 (EIFLAP)" / "BLSTA continuation 1 field 3 (CHORD)"
  std::string describe(std::string_view field) const;
};

struct Deck {
  std::string main_file;
  std::string sha256;
  UnitSystem units = UnitSystem::SI;
  std::vector<Card> cards;
  std::vector<EchoLine> echo;
  std::vector<std::string> files_read;

  std::vector<const Card*> all(std::string_view name) const;
  const Card* first(std::string_view name) const;
};

// `context` selects the cards allowed (and required): an analysis deck, or a
// figure specification file.
Deck check_deck(const DeckText& text, Diagnostics& diag, CardContext context = CardContext::Deck);

// A data file of one card (DeckFileKind::DataFile): every record must be a `card`
// card (any other is a located error), checked as in a deck; no card is required.
Deck check_data_file(const DeckText& text, Diagnostics& diag, std::string_view card);

// read_deck_text + check_deck.
Deck read_deck(const std::string& path, Diagnostics& diag, CardContext context = CardContext::Deck);

// "BLSTA field 4 (EIFLAP)" for a field at a physical position.
std::string describe_field(const CardSpec& card, const FieldSpec& f, int field_no, int continuation);

}  // namespace imra::deck
