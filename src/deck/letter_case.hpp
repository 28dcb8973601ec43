#pragma once
// The one upper- and lower-case helper of the deck language (card names, choice
// values and mode labels are case-blind; ASCII only, as the card images are).
#include <cctype>
#include <string>

namespace imra::deck {

inline std::string upper(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}
inline std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace imra::deck
