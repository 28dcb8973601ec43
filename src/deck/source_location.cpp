#include "deck/source_location.hpp"

namespace imra::deck {

std::string SourceLocation::str() const {
  std::string s = file_name();
  if (line > 0) s += ":" + std::to_string(line);
  if (line > 0 && column > 0) s += ":" + std::to_string(column);
  return s;
}

}  // namespace imra::deck
