#pragma once
// The whole contents of a file as a string ("" when it cannot be read), for tests.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace imra::testing {

inline std::string file_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace imra::testing
