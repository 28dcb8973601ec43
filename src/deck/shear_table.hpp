#pragma once
// The tabulated shear law's points (SHEARTB cards), from a deck or from a table
// file a card names (the SHEAR card of a figure specification): one check for both
// (doc/theory/structure-shear-law.md), every problem located at its card and field.
#include <string>
#include <utility>
#include <vector>

#include "deck/deck_checker.hpp"
#include "deck/diagnostics.hpp"

namespace imra::deck {

// The (strain, stress) pairs in card order. Strains must increase strictly and a
// point at zero strain must have zero stress (the law passes through the origin).
std::vector<std::pair<double, double>> shear_table_points(const std::vector<const Card*>& points, Diagnostics& diag);

struct ShearTableFile {
  std::vector<std::pair<double, double>> points;
  std::string sha256;  // of the bytes read
};

// A file of SHEARTB cards and comments (decks/shear_law_table.dat, written by
// tools/make_shear_table.py), read by the deck reader as a data file: no ENDDATA,
// no other card.
ShearTableFile read_shear_table_file(const std::string& path, Diagnostics& diag);

}  // namespace imra::deck
