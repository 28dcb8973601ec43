#pragma once
// A reference table in reference/<name>.csv: '#' header lines give the title,
// the source and its citation; rows are `id,value,note`.
#include <map>
#include <string>
#include <vector>

namespace imra::validation {

struct ReferenceValue {
  double value = 0.0;
  std::string note;
};

struct ReferenceTable {
  std::string name;
  std::string title, kind, source;   // from '# title:', '# kind:', '# source:' lines
  std::map<std::string, ReferenceValue> values;
};

// Throws std::runtime_error with file and line on malformed input.
ReferenceTable read_reference_table(const std::string& dir, const std::string& name);

}  // namespace imra::validation
