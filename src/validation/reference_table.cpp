#include "validation/reference_table.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace imra::validation {

namespace {
std::string trim(const std::string& s) {
  size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}
}  // namespace

ReferenceTable read_reference_table(const std::string& dir, const std::string& name) {
  const std::string path = dir + "/" + name + ".csv";
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read reference table " + path);
  ReferenceTable t;
  t.name = name;
  std::string line;
  int n = 0;
  bool header_seen = false;
  while (std::getline(in, line)) {
    ++n;
    line = trim(line);
    if (line.empty()) continue;
    if (line[0] == '#') {
      std::string body = trim(line.substr(1));
      auto take = [&](const char* key, std::string& dst) {
        const std::string k = std::string(key) + ":";
        if (body.rfind(k, 0) == 0) dst += (dst.empty() ? "" : " ") + trim(body.substr(k.size()));
      };
      take("title", t.title);
      take("kind", t.kind);
      take("source", t.source);
      continue;
    }
    if (!header_seen) {
      if (line.rfind("id,value", 0) != 0) throw std::runtime_error(path + ":" + std::to_string(n) + ": expected header 'id,value,note'");
      header_seen = true;
      continue;
    }
    std::stringstream ss(line);
    std::string id, value, note;
    std::getline(ss, id, ',');
    std::getline(ss, value, ',');
    std::getline(ss, note);
    try {
      size_t used = 0;
      double v = std::stod(trim(value), &used);
      if (used != trim(value).size()) throw std::invalid_argument("trailing");
      t.values[trim(id)] = {v, trim(note)};
    } catch (const std::exception&) {
      throw std::runtime_error(path + ":" + std::to_string(n) + ": value '" + value + "' is not a number");
    }
  }
  if (t.source.empty()) throw std::runtime_error(path + ": no '# source:' line (every reference needs its citation)");
  return t;
}

}  // namespace imra::validation
