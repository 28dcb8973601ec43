// PNG encoding with libpng (8-bit RGB, fixed zlib level, text chunks, no time
// chunk, so equal images give equal bytes); render_png writes the file with the one
// atomic writer (io/atomic_file.hpp).
#pragma once

#include <string>
#include <vector>

#include "plot/figure.hpp"

namespace imra::plot {

// Encodes `img` (alpha dropped; renders are opaque) with `meta` as tEXt/iTXt chunks. Throws Error.
std::vector<unsigned char> encode_png(const Image& img, const PngMetadata& meta);


}  // namespace imra::plot
