#include "deck/source_location.hpp"

#include <filesystem>

namespace imra::deck {

std::string SourceLocation::str() const {
  std::string s = file_name();
  if (line > 0) s += ":" + std::to_string(line);
  if (line > 0 && column > 0) s += ":" + std::to_string(column);
  return s;
}

std::string SourceLocation::resolve(const std::string& name) const {
  namespace fs = std::filesystem;
  const fs::path p(name);
  if (p.is_absolute() || !folder) return fs::absolute(p).lexically_normal().string();
  return (fs::path(*folder) / p).lexically_normal().string();
}

}  // namespace imra::deck
