#pragma once
// One physical line of a deck split into fields, in any of the three NASTRAN
// forms (small field, large field NAME*, free field with commas). The reader
// (deck_reader) joins lines and continuations into one CardRecord, so no
// card-specific code ever sees the form a card was written in.
#include <string>
#include <vector>

#include "deck/diagnostics.hpp"
#include "deck/source_location.hpp"

namespace imra::deck {

enum class CardFormat { Small, Large, Free };

struct RawField {
  std::string text;       // trimmed; empty = blank field
  SourceLocation where;   // first column of the field's text (or of the field if blank)
  int width = 1;          // columns to underline
  int field_no = 0;       // physical field number on its line (2..9), set by the reader
  int continuation = 0;   // 0 = first line of the card, k = k-th continuation line
};

struct LineImage {
  enum class Kind { Blank, Card, Continuation } kind = Kind::Blank;
  CardFormat format = CardFormat::Small;
  std::string name;              // upper case, without '*' (Card only)
  SourceLocation name_at;
  std::string own_marker;        // field 1 of a continuation line ("+A", "*A", "+", "")
  std::string next_marker;       // field 10 of a fixed-format line, if any
  std::vector<RawField> fields;  // data fields of this line, in order
  std::string rest;              // columns 9-80 verbatim (for free-text cards such as TITLE)
};

// Splits one physical line (already stripped of its line end). `text` is the
// shared copy of the line for diagnostics; comments ($) are removed here.
LineImage split_card_image(const std::shared_ptr<const std::string>& file, int line_no,
                           const std::shared_ptr<const std::string>& text, Diagnostics& diag);

}  // namespace imra::deck
