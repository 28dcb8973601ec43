#pragma once
// Reads a deck file (and its INCLUDEs) into normalised card records: one
// record per card, continuations joined, every field with its source location.
#include <string>
#include <vector>

#include "deck/card_image.hpp"
#include "deck/diagnostics.hpp"

namespace imra::deck {

struct CardRecord {
  std::string name;
  SourceLocation where;   // the card name
  int name_width = 1;
  CardFormat format = CardFormat::Small;
  std::vector<RawField> fields;  // data fields in declaration order
  std::string free_text;         // for free-text cards (TITLE)
};

struct EchoLine {
  std::string file;
  int line = 0;
  int depth = 0;  // INCLUDE nesting depth
  std::string text;
};

struct DeckText {
  std::string main_file;
  std::vector<CardRecord> cards;
  std::vector<EchoLine> echo;   // every physical line read, for the listing
  std::vector<std::string> files_read;
  std::string sha256;           // of the bytes of every file read, in reading order
};

DeckText read_deck_text(const std::string& path, Diagnostics& diag);

}  // namespace imra::deck
