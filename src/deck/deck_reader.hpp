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

// Limits on what is read (doc/user-guide.md, "Deck limits"): a larger file or a
// longer line is a located error; only regular files are read.
inline constexpr size_t kMaxDeckFileBytes = 16u * 1024u * 1024u;
inline constexpr size_t kMaxLineLength = 1024;
inline constexpr int kMaxIncludeDepth = 32;

// A deck ends with ENDDATA; a data file (a table of cards a card names, e.g. the
// SHEARTB table of a figure's SHEAR card) is read the same way but needs none.
enum class DeckFileKind { Deck, DataFile };

DeckText read_deck_text(const std::string& path, Diagnostics& diag, DeckFileKind kind = DeckFileKind::Deck);

// The same from bytes already in memory, as if read from `path` (INCLUDEs are
// resolved against its folder). Used by the deck fuzzer.
DeckText read_deck_string(const std::string& path, const std::string& bytes, Diagnostics& diag);

}  // namespace imra::deck
