#pragma once
// The one atomic file writer of IMRA: a whole file or nothing. The bytes go to a
// temporary file in the same folder, are flushed to disk (fsync), and the file
// is renamed over the target only when complete. Used for the listing, the
// results and CSV files (report/) and the PNG figures (plot/).
#include <string>
#include <string_view>

namespace imra::io {

// Throws std::runtime_error naming the path and the system error on failure;
// no temporary file is left behind and the target is untouched.
void write_file_atomically(const std::string& path, std::string_view contents);

}  // namespace imra::io
