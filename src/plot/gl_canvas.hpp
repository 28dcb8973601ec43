// Drawing surface on top of OSMesa: everything is given in final-image pixels
// and rasterised at `scale` x supersampling; finish() box-filters down to the
// final image, which gives the anti-aliasing.
#pragma once

#include <optional>

#include "plot/geometry.hpp"
#include "plot/osmesa_context.hpp"

namespace imra::plot {

class GlCanvas {
 public:
  // Clears to white. Throws Error when OSMesa is unusable. With a band [band_top,
  // band_bottom) of final-image rows only those rows are rasterised (a buffer of
  // width x (band_bottom - band_top) at `scale`), so that a large figure is drawn band by
  // band in a bounded buffer (figure_renderer.cpp); coordinates stay those of the whole image.
  GlCanvas(int width, int height, int scale, int band_top = 0, int band_bottom = -1);

  // Restricts drawing to an integer pixel rectangle; nullopt = whole image.
  void set_clip(const std::optional<Rect>& r);

  // Triangles in one colour; with alpha < 1 every pixel is blended once, so
  // overlapping parts of one stroke or band do not darken.
  void fill(const Triangles& tris, Color c);

  // Arbitrary polygon (concave, self-intersecting) filled with the even-odd rule.
  void fill_even_odd(const std::vector<Vec2>& poly, Color c);

  // Axis-aligned rectangle; with integer corners it covers whole pixels exactly.
  void fill_rect(double x0, double y0, double x1, double y1, Color c);

  int scale() const { return scale_; }

  // Waits for GL and returns the downsampled image (top row first, opaque); with a band,
  // an image of the whole size with only the band's rows filled.
  Image finish();
  // Waits for GL and writes the band's rows, downsampled, into `img` (width x height).
  void finish_into(Image& img);

 private:
  int width_, height_, scale_, top_, bottom_;
  OsmesaContext gl_;
  void draw_bbox(const Triangles& tris);
};

// Supersampling factor used for a figure of this size.
int supersampling_for(int width, int height);

// Final-image rows per band so that one band's raster stays within kBandPixels samples.
inline constexpr long long kBandPixels = 2'000'000;
int band_rows(int width, int scale);

}  // namespace imra::plot
