#pragma once
// Where a piece of deck text came from: file, 1-based line and column, and the
// physical line itself (for the caret display of diagnostics).
#include <memory>
#include <string>

namespace imra::deck {

struct SourceLocation {
  std::shared_ptr<const std::string> file;  // path as the user wrote it (shared between fields)
  int line = 0;                             // 1-based; 0 = not in a file
  int column = 0;                           // 1-based; 0 = whole line
  std::shared_ptr<const std::string> text;  // the physical line, without line end
  std::shared_ptr<const std::string> folder;  // absolute folder of the file: what its cards' file names are relative to

  std::string file_name() const { return file ? *file : std::string("<deck>"); }
  // "file:line:column" (column omitted when 0).
  std::string str() const;
  // A file named at this location (INCLUDE, AIRFOIL FILE, a figure's RESULTS ...):
  // absolute as written, else relative to the folder of the file that names it.
  std::string resolve(const std::string& name) const;
};

}  // namespace imra::deck
