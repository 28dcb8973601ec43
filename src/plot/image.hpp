// An 8-bit RGBA raster, top row first, as produced by plot::render().
#pragma once

#include <vector>

namespace imra::plot {

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;  // width * height * 4 bytes
};

}  // namespace imra::plot
