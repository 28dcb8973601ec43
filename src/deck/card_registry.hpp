#pragma once
// The one declaration of every deck card and field: name, position, type,
// dimension, default or required, range, help. The parser's checks, `imra cards`,
// the commented deck template and doc/deck-reference.md are all generated from it.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "deck/units.hpp"

namespace imra::deck {

enum class FieldType { Integer, Real, Choice, Text };

struct Range {
  std::optional<double> lo, hi;
  bool lo_open = false, hi_open = false;  // open = strict inequality
  bool empty() const { return !lo && !hi; }
  bool contains(double v) const;
  // "CHORD > 0", "0 <= MU <= 1"
  std::string describe(std::string_view field) const;
};

struct FieldSpec {
  std::string name;
  FieldType type = FieldType::Real;
  Dimension dim = Dimension::None;
  bool required = false;
  std::optional<std::string> default_text;  // as it would be written in the deck
  Range range;
  std::vector<std::string> choices;         // for FieldType::Choice
  std::string help;
  std::string range_note;                   // why the range is what it is (a note on a violation)

  // Fluent declaration helpers.
  FieldSpec& req() { required = true; return *this; }
  FieldSpec& def(std::string d) { default_text = std::move(d); return *this; }
  FieldSpec& gt(double v) { range.lo = v; range.lo_open = true; return *this; }
  FieldSpec& ge(double v) { range.lo = v; range.lo_open = false; return *this; }
  FieldSpec& lt(double v) { range.hi = v; range.hi_open = true; return *this; }
  FieldSpec& le(double v) { range.hi = v; range.hi_open = false; return *this; }
  FieldSpec& why(std::string note) { range_note = std::move(note); return *this; }
};

enum class CardKind {
  Data,       // an ordinary card with fields
  FreeText,   // the rest of the line is one text field (TITLE)
  Directive,  // handled by the reader itself (INCLUDE, ENDDATA)
};

// Where a card may appear: in an analysis deck, or in a figure specification
// file (plots/*.spec, read by `imra plot`). INCLUDE and ENDDATA serve both.
enum class CardContext { Deck, PlotSpec, Both };

struct CardSpec {
  std::string name;
  std::string summary;      // one line
  std::string help;         // one paragraph
  CardKind kind = CardKind::Data;
  bool repeatable = false;  // may appear more than once
  int min_count = 0;        // 1 = required card; BLSTA needs 2
  std::vector<FieldSpec> fields;  // fields[i] sits in field (i % 8) + 2 of line i / 8
  CardContext context = CardContext::Deck;
  bool allowed_in(CardContext c) const { return context == CardContext::Both || context == c; }

  const FieldSpec* field(std::string_view n) const;
  int field_index(std::string_view n) const;  // -1 if absent
};

// The registry, in the order the reference documents the cards.
const std::vector<CardSpec>& card_registry();
const CardSpec* find_card(std::string_view name);
// Known card names close to an unknown one (edit distance), best first.
std::vector<std::string> suggest_cards(std::string_view name);

// Physical position of data field i: field number on its line (2..9) and
// continuation number (0 = the first line).
inline int field_number(int i) { return i % 8 + 2; }
inline int continuation_number(int i) { return i / 8; }

}  // namespace imra::deck
