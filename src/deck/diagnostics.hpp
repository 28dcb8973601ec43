#pragma once
// Compiler-style diagnostics for decks. Reading never stops at the first error:
// every problem is collected, then all are reported before anything is solved.
//   blade.deck:42:17: error: BLSTA field 4 (EIFLAP) = -0.30 N m^2 violates EIFLAP > 0
//       BLSTA       0.5     12.0   -0.30 ...
//                           ^~~~~
#include <ostream>
#include <string>
#include <vector>

#include "deck/source_location.hpp"

namespace imra::deck {

enum class Severity { Note, Warning, Error };

struct Diagnostic {
  Severity severity = Severity::Error;
  SourceLocation where;
  int width = 1;              // caret underline width (columns)
  std::string message;
  std::string hint;           // e.g. "did you mean BLSTA?"; printed as a note line
};

class Diagnostics {
 public:
  void error(const SourceLocation& at, std::string message, int width = 1, std::string hint = {});
  void warning(const SourceLocation& at, std::string message, int width = 1, std::string hint = {});
  // An error with no source position (e.g. "missing required card ROTOR").
  void error(std::string file, std::string message);

  bool has_errors() const { return errors_ > 0; }
  int error_count() const { return errors_; }
  int warning_count() const { return warnings_; }
  const std::vector<Diagnostic>& all() const { return items_; }

  // Prints every diagnostic with its source line and caret, then a count line.
  void print(std::ostream& os) const;

 private:
  std::vector<Diagnostic> items_;
  int errors_ = 0, warnings_ = 0;
};

// One diagnostic in compiler form (used by print, and by tests).
std::string format_diagnostic(const Diagnostic& d);

}  // namespace imra::deck
