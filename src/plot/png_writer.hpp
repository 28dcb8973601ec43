// PNG encoding with libpng (8-bit RGB, fixed zlib level, text chunks, no time
// chunk, so equal images give equal bytes) and atomic file replacement.
#pragma once

#include <string>
#include <vector>

#include "plot/figure.hpp"

namespace imra::plot {

// Encodes `img` (alpha dropped; renders are opaque) with `meta` as tEXt/iTXt chunks. Throws Error.
std::vector<unsigned char> encode_png(const Image& img, const PngMetadata& meta);

// Writes `bytes` to `path` via a temporary file in the same folder and std::rename.
// On failure removes the temporary file, leaves `path` untouched and throws Error.
void write_file_atomically(const std::string& path, const std::vector<unsigned char>& bytes);

}  // namespace imra::plot
