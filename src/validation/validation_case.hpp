#pragma once
// A validation case: validation/cases/<name>/case.txt names the deck and lists
// the checks, one per line (doc/validation.md):
//   title   <text>
//   labels  <ctest labels, ';'-separated>
//   deck    <deck file, relative to the case folder>
//   check   <quantity>  <table>:<id>   <tolerance>        against a reference table
//   same    <quantity>  <other deck>   <tolerance> [<other quantity>]   against a second deck (second
//                                                      method): the same quantity, or the one named last
//   rate    <quantity>  <table>:<id>   <n1,n2,...>  <expected>  <tolerance>   observed mesh convergence rate
// Tolerances: `0.05%` is relative, a bare number absolute.
#include <string>
#include <vector>

namespace imra::validation {

struct Tolerance {
  bool relative = false;
  double value = 0.0;
  std::string text;
};

struct Check {
  enum class Kind { Reference, Same, Rate } kind = Kind::Reference;
  int line = 0;
  std::string quantity;
  std::string table, id;      // Reference, Rate
  std::string other_deck;     // Same
  std::string other_quantity; // Same: the second deck's quantity (empty: `quantity`)
  std::vector<int> meshes;    // Rate
  double expected_rate = 0.0; // Rate
  Tolerance tolerance;
};

struct ValidationCase {
  std::string dir, name, title, labels, deck;
  std::vector<Check> checks;
};

// Throws std::runtime_error with file:line on malformed lines.
ValidationCase read_validation_case(const std::string& dir);
Tolerance parse_tolerance(const std::string& text);

}  // namespace imra::validation
