#pragma once
// Reading one field's text as the type its declaration asks for, with the
// NASTRAN rules: a real carries a decimal point (1.5, 2., .5, 1.5E-3, 1.5-3),
// an integer never does.
#include <optional>
#include <string>
#include <string_view>

namespace imra::deck {

struct ParsedNumber {
  bool ok = false;
  double value = 0.0;
  std::string problem;  // why it failed, in words, when !ok
};

// Integer field: optional sign and digits only.
ParsedNumber parse_integer_field(std::string_view text);
// Real field: decimal point required; exponent as E/D with optional sign, or the
// NASTRAN short form with a bare sign ("1.5-3" = 1.5e-3).
ParsedNumber parse_real_field(std::string_view text);

}  // namespace imra::deck
