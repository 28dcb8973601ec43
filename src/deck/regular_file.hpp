#pragma once
// Reads a file a deck names, within limits: only a regular file (a device, FIFO
// or socket could be read forever, or block), at most `limit` bytes.
#include <cstddef>
#include <string>

namespace imra::deck {

struct FileBytes {
  bool ok = false;
  std::string bytes;  // the contents when ok
  std::string why;    // "no such file", "not a regular file ...", ... when not ok
};

FileBytes read_regular_file(const std::string& path, size_t limit);

}  // namespace imra::deck
