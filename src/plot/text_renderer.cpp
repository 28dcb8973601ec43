// FreeType-based text layout (markup -> glyph positions) and anti-aliased compositing.
#include "plot/text_renderer.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "plot/markup.hpp"

namespace imra::plot {

struct TextRenderer::Impl {
  FT_Library library = nullptr;
  FT_Face faces[2] = {nullptr, nullptr};
  long current_size[2] = {-1, -1};

  void set_size(int face, long size_26_6) {
    if (current_size[face] == size_26_6) return;
    if (FT_Set_Char_Size(faces[face], 0, size_26_6, static_cast<FT_UInt>(kDpi), static_cast<FT_UInt>(kDpi)) != 0)
      throw Error("plot: FreeType cannot set a character size of " + std::to_string(size_26_6 / 64.0) + " pt");
    current_size[face] = size_26_6;
  }
};

namespace {

constexpr double kScriptScale = 0.70;  // size of sub/superscripts relative to their base
constexpr double kSupRise = 0.38;      // superscript baseline raise, in base em
constexpr double kSubDrop = 0.17;      // subscript baseline drop, in base em
constexpr double kAscent = 0.80;       // layout ascent, in em (cap height plus a little)
constexpr double kDescent = 0.22;      // layout descent, in em
constexpr double kCapHeight = 0.73;    // DejaVu Sans capital and digit height, in em

double em_px(long size_26_6) { return size_26_6 / 64.0 * kDpi / 72.0; }

struct Shaper {
  TextRenderer::Impl& ft;
  TextBlock& out;
  long pen = 0;
  int prev_face = -1;
  unsigned prev_glyph = 0;
  long prev_size = 0;

  void run(const std::vector<MarkupItem>& items, long size, long rise) {
    for (const auto& it : items) {
      if (it.is_script) {
        script(it, size, rise);
      } else {
        glyph(it, size, rise);
      }
    }
  }

  void glyph(const MarkupItem& it, long size, long rise) {
    int face = it.italic ? 1 : 0;
    unsigned gi = FT_Get_Char_Index(ft.faces[face], it.cp);
    if (gi == 0 && face == 1) {
      face = 0;
      gi = FT_Get_Char_Index(ft.faces[0], it.cp);
    }
    ft.set_size(face, size);
    if (prev_face == face && prev_size == size && prev_glyph != 0 && gi != 0 && FT_HAS_KERNING(ft.faces[face])) {
      FT_Vector k{};
      if (FT_Get_Kerning(ft.faces[face], prev_glyph, gi, FT_KERNING_UNFITTED, &k) == 0) pen += k.x;
    }
    if (prev_face == 1 && face == 0) pen += std::lround(0.04 * em_px(size) * 64);  // italic correction
    if (FT_Load_Glyph(ft.faces[face], gi, FT_LOAD_NO_BITMAP | FT_LOAD_TARGET_LIGHT) != 0)
      throw Error("plot: FreeType cannot load the glyph for U+" + std::to_string(static_cast<unsigned>(it.cp)));
    out.glyphs.push_back({face, gi, size, pen, rise});
    pen += ft.faces[face]->glyph->linearHoriAdvance >> 10;  // 16.16 -> 26.6
    const double em = em_px(size);
    out.ascent = std::max(out.ascent, rise + kAscent * em);
    out.descent = std::max(out.descent, -rise + kDescent * em);
    prev_face = face;
    prev_glyph = gi;
    prev_size = size;
  }

  void script(const MarkupItem& it, long size, long rise) {
    const double em = em_px(size);
    const long small = std::max<long>(64 * 4, std::lround(size * kScriptScale));
    if (prev_face == 1) pen += std::lround(0.05 * em * 64);  // keep scripts clear of a slanted base
    const long start = pen;
    long end = pen;
    if (!it.sub.empty()) {
      pen = start;
      prev_face = -1;
      run(it.sub, small, rise - std::lround(kSubDrop * em));
      end = std::max(end, pen);
    }
    if (!it.sup.empty()) {
      pen = start;
      prev_face = -1;
      run(it.sup, small, rise + std::lround(kSupRise * em));
      end = std::max(end, pen);
    }
    pen = end;
    prev_face = -1;
  }
};

}  // namespace

TextRenderer::TextRenderer(const std::string& font_dir) : impl_(std::make_unique<Impl>()) {
  const std::string names[2] = {"DejaVuSans.ttf", "DejaVuSans-Oblique.ttf"};
  std::string paths[2];
  for (int i = 0; i < 2; ++i) {
    paths[i] = (std::filesystem::path(font_dir) / names[i]).string();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(paths[i], ec))
      throw Error("plot: font file not found: " + paths[i] +
                  " (install fonts-dejavu-core, or point IMRA_FONT_DIR / plot::set_font_dir at the folder)");
  }
  if (FT_Init_FreeType(&impl_->library) != 0) throw Error("plot: cannot initialise FreeType");
  for (int i = 0; i < 2; ++i) {
    if (FT_New_Face(impl_->library, paths[i].c_str(), 0, &impl_->faces[i]) != 0) {
      for (auto* f : impl_->faces)
        if (f != nullptr) FT_Done_Face(f);
      FT_Done_FreeType(impl_->library);
      throw Error("plot: FreeType cannot read font file " + paths[i]);
    }
  }
}

TextRenderer::~TextRenderer() {
  for (auto* f : impl_->faces)
    if (f != nullptr) FT_Done_Face(f);
  if (impl_->library != nullptr) FT_Done_FreeType(impl_->library);
}

TextBlock TextRenderer::shape(const std::string& markup, double size_pt) {
  TextBlock block;
  const auto items = parse_markup(markup);
  if (items.empty()) return block;
  Shaper shaper{*impl_, block};
  shaper.run(items, std::lround(size_pt * 64), 0);
  block.em = em_px(std::lround(size_pt * 64));
  block.width = shaper.pen / 64.0;
  return block;
}

const TextRenderer::Bitmap& TextRenderer::glyph_bitmap(const PlacedGlyph& g, int subpixel) {
  const auto key = std::make_tuple(g.face, g.glyph_index, g.size_26_6, subpixel);
  if (auto it = cache_.find(key); it != cache_.end()) return it->second;
  impl_->set_size(g.face, g.size_26_6);
  FT_Face face = impl_->faces[g.face];
  Bitmap bm;
  if (FT_Load_Glyph(face, g.glyph_index, FT_LOAD_NO_BITMAP | FT_LOAD_TARGET_LIGHT) == 0) {
    FT_GlyphSlot slot = face->glyph;
    if (slot->format == FT_GLYPH_FORMAT_OUTLINE) FT_Outline_Translate(&slot->outline, subpixel * 16, 0);
    if (FT_Render_Glyph(slot, FT_RENDER_MODE_LIGHT) == 0) {
      const FT_Bitmap& b = slot->bitmap;
      bm.left = slot->bitmap_left;
      bm.top = slot->bitmap_top;
      bm.width = static_cast<int>(b.width);
      bm.rows = static_cast<int>(b.rows);
      bm.coverage.resize(static_cast<std::size_t>(bm.width) * bm.rows);
      for (int r = 0; r < bm.rows; ++r)
        for (int c = 0; c < bm.width; ++c)
          bm.coverage[static_cast<std::size_t>(r) * bm.width + c] = b.buffer[r * b.pitch + c];
    }
  }
  return cache_.emplace(key, std::move(bm)).first->second;
}

InkBox TextRenderer::draw(Image& img, const TextBlock& block, double x, double y, HAlign h, VAlign v,
                          Color color, bool rotated) {
  InkBox ink;
  if (block.empty()) return ink;

  // 1. Rasterise the block into a coverage buffer in text coordinates (baseline origin, y down).
  struct Piece {
    const Bitmap* bm;
    int x, y;  // top-left of the bitmap in text coordinates
  };
  std::vector<Piece> pieces;
  int u0 = 1 << 30, v0 = 1 << 30, u1 = -(1 << 30), v1 = -(1 << 30);
  for (const auto& g : block.glyphs) {
    long ix = g.x_26_6 >> 6;
    int sub = static_cast<int>(((g.x_26_6 - ix * 64) + 8) / 16);
    if (sub == 4) { ++ix; sub = 0; }
    const Bitmap& bm = glyph_bitmap(g, sub);
    if (bm.width == 0 || bm.rows == 0) continue;
    Piece p{&bm, static_cast<int>(ix) + bm.left, -static_cast<int>(g.rise_px) - bm.top};
    pieces.push_back(p);
    u0 = std::min(u0, p.x);
    v0 = std::min(v0, p.y);
    u1 = std::max(u1, p.x + bm.width);
    v1 = std::max(v1, p.y + bm.rows);
  }
  if (pieces.empty()) return ink;
  const int cw = u1 - u0, ch = v1 - v0;
  std::vector<unsigned char> cov(static_cast<std::size_t>(cw) * ch, 0);
  for (const auto& p : pieces)
    for (int r = 0; r < p.bm->rows; ++r)
      for (int c = 0; c < p.bm->width; ++c) {
        auto& dst = cov[static_cast<std::size_t>(p.y - v0 + r) * cw + (p.x - u0 + c)];
        dst = static_cast<unsigned char>(std::min(255, dst + p.bm->coverage[static_cast<std::size_t>(r) * p.bm->width + c]));
      }

  // 2. Place the baseline origin so that the layout box is aligned on (x, y).
  const double w = block.width, a = block.ascent, d = block.descent;
  double ox, oy;
  if (!rotated) {
    ox = x - (h == HAlign::Left ? 0 : h == HAlign::Center ? w / 2 : w);
    oy = y - (v == VAlign::Top        ? -a
              : v == VAlign::Center   ? (d - a) / 2
              : v == VAlign::CapCenter ? -kCapHeight * block.em / 2
              : v == VAlign::Baseline ? 0
                                      : d);
  } else {
    ox = x + (h == HAlign::Left ? a : h == HAlign::Center ? (a - d) / 2 : -d);
    oy = y + (v == VAlign::Top ? w : (v == VAlign::Center || v == VAlign::CapCenter) ? w / 2 : 0);
  }
  const int ix = static_cast<int>(std::lround(ox)), iy = static_cast<int>(std::lround(oy));

  // 3. Blend with the text colour (straight alpha, integer arithmetic for determinism).
  const int sr = std::lround(color.r * 255), sg = std::lround(color.g * 255), sb = std::lround(color.b * 255);
  const int sa = std::lround(std::clamp(color.a, 0.f, 1.f) * 255);
  ink.x0 = img.width; ink.y0 = img.height; ink.x1 = 0; ink.y1 = 0;
  for (int r = 0; r < ch; ++r)
    for (int c = 0; c < cw; ++c) {
      const int cv = cov[static_cast<std::size_t>(r) * cw + c];
      if (cv == 0) continue;
      const int tu = u0 + c, tv = v0 + r;
      const int px = rotated ? ix + tv : ix + tu;
      const int py = rotated ? iy - tu - 1 : iy + tv;
      if (px < 0 || py < 0 || px >= img.width || py >= img.height) continue;
      const int al = (cv * sa + 127) / 255;
      unsigned char* p = &img.rgba[(static_cast<std::size_t>(py) * img.width + px) * 4];
      p[0] = static_cast<unsigned char>((p[0] * (255 - al) + sr * al + 127) / 255);
      p[1] = static_cast<unsigned char>((p[1] * (255 - al) + sg * al + 127) / 255);
      p[2] = static_cast<unsigned char>((p[2] * (255 - al) + sb * al + 127) / 255);
      ink.x0 = std::min(ink.x0, px); ink.y0 = std::min(ink.y0, py);
      ink.x1 = std::max(ink.x1, px + 1); ink.y1 = std::max(ink.y1, py + 1);
    }
  if (ink.x1 <= ink.x0) ink = InkBox{};
  return ink;
}

}  // namespace imra::plot
