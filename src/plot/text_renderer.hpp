// FreeType text: lays out markup into positioned glyphs and composites them,
// anti-aliased, straight into the final (already downsampled) image.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "plot/figure.hpp"

namespace imra::plot {

// One glyph of a laid-out string; positions in 1/64 px from the pen start on the baseline.
struct PlacedGlyph {
  int face;              // 0 regular, 1 oblique
  unsigned glyph_index;
  long size_26_6;        // character size in 1/64 pt
  long x_26_6;           // pen position of the glyph origin
  long rise_px;          // baseline shift, positive up, whole pixels
};

// A laid-out string. ascent/descent are layout extents (not ink), positive.
struct TextBlock {
  std::vector<PlacedGlyph> glyphs;
  double width = 0, ascent = 0, descent = 0;
  double em = 0;  // px size of the base font
  bool empty() const { return glyphs.empty(); }
  double height() const { return ascent + descent; }
};

enum class HAlign { Left, Center, Right };
// CapCenter: capital letters and digits centred on y (for tick labels).
enum class VAlign { Top, Center, CapCenter, Baseline, Bottom };

// Pixel box actually drawn (ink), for callers that need it.
struct InkBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // half-open; empty when x0 == x1
};

class TextRenderer {
 public:
  // Loads DejaVuSans.ttf and DejaVuSans-Oblique.ttf from `font_dir`; throws Error naming a missing file.
  explicit TextRenderer(const std::string& font_dir);
  ~TextRenderer();
  TextRenderer(const TextRenderer&) = delete;
  TextRenderer& operator=(const TextRenderer&) = delete;

  TextBlock shape(const std::string& markup, double size_pt);

  struct Impl;  // FreeType handles (opaque)

  // Composites `block` into `img` so that its layout box is aligned on (x, y).
  // rotated = reads bottom to top (y-axis labels); alignment then refers to the rotated box.
  InkBox draw(Image& img, const TextBlock& block, double x, double y, HAlign h, VAlign v, Color color,
              bool rotated = false);

 private:
  struct Bitmap {
    int left = 0, top = 0, width = 0, rows = 0;
    std::vector<unsigned char> coverage;
  };
  std::unique_ptr<Impl> impl_;
  std::map<std::tuple<int, unsigned, long, int>, Bitmap> cache_;

  const Bitmap& glyph_bitmap(const PlacedGlyph& g, int subpixel);
};

// Text sizes are given in points on a 100 dpi raster.
constexpr double kDpi = 100.0;
inline double pt_to_px(double pt) { return pt * kDpi / 72.0; }

}  // namespace imra::plot
