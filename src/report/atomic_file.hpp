#pragma once
// Writes a whole file or nothing: the text goes to a temporary file in the same
// folder, which is renamed over the target only when complete.
#include <string>

namespace imra::report {

// Throws std::runtime_error naming the path and the system error on failure;
// no temporary file is left behind.
void write_file_atomically(const std::string& path, const std::string& contents);

}  // namespace imra::report
