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
//   relchange <table>:<id> <tolerance> <decrease|increase> expect <AGREE|DISAGREE> <quantity a> <quantity b>
//           a published relative change: decrease = 100 (|a| - |b|) / |a|, increase = 100 (|b| - |a|) / |a|,
//           against the table's value within the tolerance (percentage points)
//   claim   <table>:<id> <ALL|MOST|ANY> <tolerance> expect <HOLDS|FAILS> <quantity a> [<quantity b>]
//           a published qualitative statement: the sign of a (or of b - a) is the table's value (+1, -1;
//           0: |value| within the tolerance, relative to |a| with %) at all, most (more than half) or
//           any of the points a `[*]` in the quantities runs over
// `expect` is the verdict IMRA is known to give (the data file records it beside the case: a claim
// IMRA does not reproduce is expected to FAIL, with its explanation in doc/theory/paper-examples.md);
// the check passes when the verdict is the expected one.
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
  enum class Kind { Reference, Same, Rate, RelChange, Claim } kind = Kind::Reference;
  int line = 0;
  std::string quantity;
  std::string table, id;      // Reference, Rate
  std::string other_deck;     // Same
  std::string other_quantity; // Same: the second deck's quantity (empty: `quantity`)
  std::vector<int> meshes;    // Rate
  double expected_rate = 0.0; // Rate
  Tolerance tolerance;
  std::string direction;      // RelChange: decrease | increase
  std::string quantifier;     // Claim: ALL | MOST | ANY
  std::string expect;         // RelChange: AGREE | DISAGREE; Claim: HOLDS | FAILS
};

struct ValidationCase {
  std::string dir, name, title, labels, deck;
  std::vector<Check> checks;
};

// Throws std::runtime_error with file:line on malformed lines.
ValidationCase read_validation_case(const std::string& dir);
Tolerance parse_tolerance(const std::string& text);

}  // namespace imra::validation
