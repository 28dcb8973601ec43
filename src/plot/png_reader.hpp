#pragma once
// The one PNG decoder of the tests (plot/png_test.cpp, the figures' tests): the
// pixels and the text chunks of a PNG held in memory (so that no FILE* lives
// across libpng's setjmp). The program itself only writes PNGs (png_writer.hpp).
// Header-only; the test executables link PNG::PNG.
#include <png.h>

#include <algorithm>
#include <csetjmp>
#include <string>
#include <utility>
#include <vector>

namespace imra::plot {

struct DecodedPng {
  int width = 0, height = 0, channels = 0;  // 0 x 0: not a readable PNG
  std::vector<unsigned char> pixels;         // row-major, `channels` bytes per pixel
  std::vector<std::pair<std::string, std::string>> text;  // in file order
  std::string get(const std::string& key) const {
    for (const auto& [k, v] : text)
      if (k == key) return v;
    return "<missing>";
  }
};

namespace detail {
struct PngBytes {
  const std::string* data;
  size_t pos = 0;
};
inline void png_read_memory(png_structp png, png_bytep out, png_size_t n) {
  auto* b = static_cast<PngBytes*>(png_get_io_ptr(png));
  if (b->pos + n > b->data->size()) png_error(png, "truncated PNG");
  std::copy(b->data->begin() + static_cast<long>(b->pos), b->data->begin() + static_cast<long>(b->pos + n), out);
  b->pos += n;
}
}  // namespace detail

// Decodes the bytes of a PNG file; an empty DecodedPng if they are not one.
inline DecodedPng read_png(const std::string& bytes) {
  DecodedPng out;
  detail::PngBytes in{&bytes, 0};
  if (bytes.size() < 8) return out;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return DecodedPng{};
  }
  png_set_read_fn(png, &in, detail::png_read_memory);
  png_read_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  out.width = static_cast<int>(png_get_image_width(png, info));
  out.height = static_cast<int>(png_get_image_height(png, info));
  out.channels = png_get_channels(png, info);
  png_bytepp rows = png_get_rows(png, info);
  for (int r = 0; r < out.height; ++r) out.pixels.insert(out.pixels.end(), rows[r], rows[r] + out.width * out.channels);
  png_textp texts = nullptr;
  const int n = png_get_text(png, info, &texts, nullptr);
  for (int i = 0; i < n; ++i) out.text.emplace_back(texts[i].key, texts[i].text);
  png_destroy_read_struct(&png, &info, nullptr);
  return out;
}

}  // namespace imra::plot
