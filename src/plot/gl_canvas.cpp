// Legacy-GL (vertex arrays, fixed function) drawing with stencil tricks for
// single-coverage blending and even-odd polygon fills, plus box downsampling.
#include "plot/gl_canvas.hpp"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>

namespace imra::plot {
namespace {

void set_color(Color c) { glColor4f(c.r, c.g, c.b, c.a); }

void draw_triangles(const Triangles& tris) {
  if (tris.empty()) return;
  glVertexPointer(2, GL_FLOAT, 0, tris.data());
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(tris.size() / 2));
}

}  // namespace

int supersampling_for(int width, int height) {
  // 3x3 samples per pixel while the raster stays moderate; less for huge figures.
  const long long px = static_cast<long long>(width) * height;
  int s = px <= 2'500'000 ? 3 : px <= 6'000'000 ? 2 : 1;
  while (s > 1 && std::max(width, height) * s > OsmesaContext::max_size()) --s;
  return s;
}

int band_rows(int width, int scale) {
  const long long per_row = static_cast<long long>(width) * scale * scale;
  return static_cast<int>(std::max<long long>(1, kBandPixels / std::max<long long>(1, per_row)));
}

GlCanvas::GlCanvas(int width, int height, int scale, int band_top, int band_bottom)
    : width_(width),
      height_(height),
      scale_(scale),
      top_(band_top),
      bottom_(band_bottom < 0 ? height : band_bottom),
      gl_(width * scale, (bottom_ - top_) * scale) {
  glViewport(0, 0, width * scale, (bottom_ - top_) * scale);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, width, bottom_, top_, -1, 1);  // final-image pixels of the band, y down
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_DITHER);
  glDisable(GL_CULL_FACE);
  glDisable(GL_LIGHTING);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_STENCIL_TEST);
  glShadeModel(GL_FLAT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glEnableClientState(GL_VERTEX_ARRAY);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glStencilMask(0xFF);
  glClearColor(1, 1, 1, 1);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

void GlCanvas::set_clip(const std::optional<Rect>& r) {
  if (!r) {
    glDisable(GL_SCISSOR_TEST);
    return;
  }
  const int x0 = static_cast<int>(std::lround(r->x0)) * scale_, x1 = static_cast<int>(std::lround(r->x1)) * scale_;
  const int y0 = (static_cast<int>(std::lround(r->y0)) - top_) * scale_,
            y1 = (static_cast<int>(std::lround(r->y1)) - top_) * scale_;
  glEnable(GL_SCISSOR_TEST);
  glScissor(x0, (bottom_ - top_) * scale_ - y1, std::max(0, x1 - x0), std::max(0, y1 - y0));
}

// Resets the stencil to zero over the bounding box of `tris` (colour writes off).
void GlCanvas::draw_bbox(const Triangles& tris) {
  float x0 = tris[0], x1 = tris[0], y0 = tris[1], y1 = tris[1];
  for (std::size_t i = 0; i + 1 < tris.size(); i += 2) {
    x0 = std::min(x0, tris[i]);
    x1 = std::max(x1, tris[i]);
    y0 = std::min(y0, tris[i + 1]);
    y1 = std::max(y1, tris[i + 1]);
  }
  x0 -= 1; y0 -= 1; x1 += 1; y1 += 1;
  const Triangles quad = {x0, y0, x1, y0, x1, y1, x0, y0, x1, y1, x0, y1};
  draw_triangles(quad);
}

void GlCanvas::fill(const Triangles& tris, Color c) {
  if (tris.empty() || c.a <= 0) return;
  set_color(c);
  if (c.a >= 1) {
    draw_triangles(tris);
    return;
  }
  // Pass 1: paint where the stencil is 0 and mark painted pixels.
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_EQUAL, 0, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
  draw_triangles(tris);
  // Pass 2: clear the marks again.
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glStencilFunc(GL_ALWAYS, 0, 0xFF);
  glStencilOp(GL_ZERO, GL_ZERO, GL_ZERO);
  draw_bbox(tris);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDisable(GL_STENCIL_TEST);
}

void GlCanvas::fill_even_odd(const std::vector<Vec2>& poly, Color c) {
  if (poly.size() < 3 || c.a <= 0) return;
  Triangles fan;
  fan.reserve(poly.size() * 6);
  for (std::size_t i = 1; i + 1 < poly.size(); ++i)
    for (const Vec2& v : {poly[0], poly[i], poly[i + 1]}) {
      fan.push_back(static_cast<float>(v.x));
      fan.push_back(static_cast<float>(v.y));
    }
  // Pass 1: toggle the stencil's low bit for every triangle covering a pixel.
  glEnable(GL_STENCIL_TEST);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glStencilFunc(GL_ALWAYS, 0, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
  glStencilMask(0x01);
  draw_triangles(fan);
  glStencilMask(0xFF);
  // Pass 2: paint (and reset) where the bit is set: inside by the even-odd rule.
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glStencilFunc(GL_EQUAL, 1, 0x01);
  glStencilOp(GL_ZERO, GL_ZERO, GL_ZERO);
  set_color(c);
  draw_bbox(fan);
  glDisable(GL_STENCIL_TEST);
}

void GlCanvas::fill_rect(double x0, double y0, double x1, double y1, Color c) {
  const auto fx0 = static_cast<float>(x0), fy0 = static_cast<float>(y0);
  const auto fx1 = static_cast<float>(x1), fy1 = static_cast<float>(y1);
  fill(Triangles{fx0, fy0, fx1, fy0, fx1, fy1, fx0, fy0, fx1, fy1, fx0, fy1}, c);
}

Image GlCanvas::finish() {
  Image img;
  img.width = width_;
  img.height = height_;
  img.rgba.assign(static_cast<std::size_t>(width_) * height_ * 4, 255);
  finish_into(img);
  return img;
}

void GlCanvas::finish_into(Image& img) {
  glFinish();
  const unsigned char* src = gl_.pixels();
  const int sw = width_ * scale_, sh = (bottom_ - top_) * scale_;
  const int n = scale_ * scale_;
  std::vector<unsigned> acc(static_cast<std::size_t>(width_) * 3);
  for (int r = top_; r < bottom_; ++r) {
    std::fill(acc.begin(), acc.end(), 0u);
    for (int k = 0; k < scale_; ++k) {
      const int srow = sh - 1 - ((r - top_) * scale_ + k);  // the GL buffer is bottom row first
      const unsigned char* line = src + static_cast<std::size_t>(srow) * sw * 4;
      for (int c = 0; c < width_; ++c)
        for (int j = 0; j < scale_; ++j) {
          const unsigned char* p = line + (static_cast<std::size_t>(c) * scale_ + j) * 4;
          acc[c * 3] += p[0];
          acc[c * 3 + 1] += p[1];
          acc[c * 3 + 2] += p[2];
        }
    }
    unsigned char* out = &img.rgba[static_cast<std::size_t>(r) * width_ * 4];
    for (int c = 0; c < width_; ++c) {
      out[c * 4] = static_cast<unsigned char>((acc[c * 3] + n / 2) / n);
      out[c * 4 + 1] = static_cast<unsigned char>((acc[c * 3 + 1] + n / 2) / n);
      out[c * 4 + 2] = static_cast<unsigned char>((acc[c * 3 + 2] + n / 2) / n);
      out[c * 4 + 3] = 255;
    }
  }
}

}  // namespace imra::plot
