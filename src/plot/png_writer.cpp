// libpng encoder into memory, atomic file write, and render_png().
#include "plot/png_writer.hpp"

#include "io/atomic_file.hpp"

#include <png.h>
#include <unistd.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace imra::plot {
namespace {

struct Sink {
  std::vector<unsigned char>* bytes;
  char error[256];
};

void on_error(png_structp png, png_const_charp msg) {
  auto* sink = static_cast<Sink*>(png_get_error_ptr(png));
  std::snprintf(sink->error, sizeof sink->error, "%s", msg);
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}

void on_write(png_structp png, png_bytep data, png_size_t n) {
  auto* sink = static_cast<Sink*>(png_get_io_ptr(png));
  sink->bytes->insert(sink->bytes->end(), data, data + n);
}

void on_flush(png_structp) {}

bool is_ascii(const std::string& s) {
  for (unsigned char c : s)
    if (c < 32 || c > 126) return false;
  return true;
}

void check_key(const std::string& key) {
  if (key.empty() || key.size() > 79 || !is_ascii(key) || key.front() == ' ' || key.back() == ' ' ||
      key.find("  ") != std::string::npos)
    throw Error("plot: PNG text key \"" + key +
                "\" is invalid (1-79 printable ASCII characters, no leading, trailing or double spaces)");
}

// The libpng calls; kept free of C++ objects with destructors because of longjmp.
bool encode_raw(const Image& img, png_text* texts, int ntexts, png_bytep* rows, Sink* sink) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, sink, on_error, on_warning);
  if (png == nullptr) {
    std::snprintf(sink->error, sizeof sink->error, "png_create_write_struct failed");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    std::snprintf(sink->error, sizeof sink->error, "png_create_info_struct failed");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, sink, on_write, on_flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(img.width), static_cast<png_uint_32>(img.height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 6);
  if (ntexts > 0) png_set_text(png, info, texts, ntexts);
  png_write_info(png, info);
  png_set_filler(png, 0, PNG_FILLER_AFTER);  // input rows are RGBA; drop the alpha byte
  png_write_image(png, rows);
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

std::vector<unsigned char> encode_png(const Image& img, const PngMetadata& meta) {
  if (img.width <= 0 || img.height <= 0 || img.rgba.size() != static_cast<std::size_t>(img.width) * img.height * 4)
    throw Error("plot: cannot encode an empty or inconsistent image as PNG");
  std::vector<png_text> texts(meta.text.size());
  for (std::size_t i = 0; i < meta.text.size(); ++i) {
    const auto& [key, value] = meta.text[i];
    check_key(key);
    if (value.find('\0') != std::string::npos) throw Error("plot: PNG text \"" + key + "\" contains a NUL byte");
    png_text& t = texts[i];
    std::memset(&t, 0, sizeof t);
    t.key = const_cast<char*>(key.c_str());
    t.text = const_cast<char*>(value.c_str());
    if (is_ascii(value)) {
      t.compression = PNG_TEXT_COMPRESSION_NONE;
      t.text_length = value.size();
    } else {
      t.compression = PNG_ITXT_COMPRESSION_NONE;  // UTF-8 value
      t.itxt_length = value.size();
      t.lang = const_cast<char*>("");
      t.lang_key = const_cast<char*>("");
    }
  }
  std::vector<png_bytep> rows(img.height);
  for (int r = 0; r < img.height; ++r)
    rows[r] = const_cast<png_bytep>(&img.rgba[static_cast<std::size_t>(r) * img.width * 4]);
  std::vector<unsigned char> bytes;
  bytes.reserve(static_cast<std::size_t>(img.width) * img.height / 4);
  Sink sink{&bytes, {0}};
  if (!encode_raw(img, texts.data(), static_cast<int>(texts.size()), rows.data(), &sink))
    throw Error(std::string("plot: libpng failed to encode the image: ") + sink.error);
  return bytes;
}

void render_png(const Figure& fig, const std::string& path, const PngMetadata& meta) {
  const Image img = render(fig);
  const std::vector<unsigned char> bytes = encode_png(img, meta);
  try {
    io::write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  } catch (const std::runtime_error& e) {
    throw Error(std::string("plot: ") + e.what());
  }
}

}  // namespace imra::plot
