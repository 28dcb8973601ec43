#include "deck/regular_file.hpp"

#include <filesystem>
#include <fstream>

namespace imra::deck {

FileBytes read_regular_file(const std::string& path, size_t limit) {
  namespace fs = std::filesystem;
  FileBytes r;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) {
    r.why = "no such file";
    return r;
  }
  if (fs::is_directory(st)) {
    r.why = "is a directory";
    return r;
  }
  if (!fs::is_regular_file(st)) {
    r.why = "not a regular file (a device, FIFO or socket is not read)";
    return r;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    r.why = "permission denied";
    return r;
  }
  // In chunks, so that a size the file system does not report (/proc) is still bounded.
  char chunk[65536];
  while (r.bytes.size() <= limit && in.read(chunk, sizeof chunk).gcount() > 0)
    r.bytes.append(chunk, static_cast<size_t>(in.gcount()));
  if (in.bad()) {
    r.bytes.clear();
    r.why = "read error";
    return r;
  }
  if (r.bytes.size() > limit) {
    r.bytes.clear();
    r.why = "larger than the limit of " + std::to_string(limit / (1024 * 1024)) + " MiB";
    return r;
  }
  r.ok = true;
  return r;
}

}  // namespace imra::deck
