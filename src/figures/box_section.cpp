#include "figures/box_section.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <fmt/format.h>

namespace imra::figures {

namespace {

struct Box2 {
  double y0, y1, z0, z1;
  double yc() const { return 0.5 * (y0 + y1); }
  double zc() const { return 0.5 * (z0 + z1); }
};

}  // namespace

plot::Color box_fill(int material) {
  return material == 0 ? plot::Color{0.68f, 0.80f, 0.91f} : plot::Color{0.96f, 0.66f, 0.33f};
}

plot::Figure box_section(const BoxSectionData& d, const FigureOptions& o) {
  const int m0 = 0, mL = 1;
  structure::CrossSection sec;
  try {
    sec = structure::thin_walled_box(d.box, structure::BoxMaterials::flanges_and_inner_sides(m0, mL), d.centre);
  } catch (const std::invalid_argument& e) {
    throw FigureError(std::string("box section: ") + e.what() + " (C = " + fmt::format("{:.4g}", d.box.c) + ", H = " + fmt::format("{:.4g}", d.box.h) +
                      ", T1 = " + fmt::format("{:.4g}", d.box.t1) + ", T2 = " + fmt::format("{:.4g}", d.box.t2) + ")");
  }
  const std::string u = d.unit;
  const std::string lam = d.lambda_deg ? "\\Lambda = " + fmt::format("{:.3g}", *d.lambda_deg) + "\\deg" : "\\Lambda";

  plot::Figure fig;
  apply_size(fig, Kind::Section, o);
  fig.title = "Composite box section to scale (Celi 1992, Fig. 4; Example III layup)";
  plot::Axes ax;
  ax.xlabel = "Chordwise y_0 (" + u + "), + toward the leading edge";
  ax.ylabel = "z_0 (" + u + ")";
  ax.equal_aspect = true;
  ax.grid = false;
  ax.legend = plot::Axes::Legend::None;

  Box2 all{1e300, -1e300, 1e300, -1e300};
  std::vector<std::pair<std::string, Box2>> rects;
  for (const auto& p : sec.patches()) {
    const auto* r = std::get_if<structure::RectanglePatch>(&p.shape);
    if (!r) continue;
    const Box2 b{r->y_min, r->y_max, r->z_min, r->z_max};
    rects.emplace_back(p.name, b);
    all = {std::min(all.y0, b.y0), std::max(all.y1, b.y1), std::min(all.z0, b.z0), std::max(all.z1, b.z1)};
    plot::Polygon poly;
    poly.x = {b.y0, b.y1, b.y1, b.y0};
    poly.y = {b.z0, b.z0, b.z1, b.z1};
    poly.fill = box_fill(p.material);
    poly.edge = {0, 0, 0};
    poly.edge_width = 1.0;
    ax.polygons.push_back(std::move(poly));
  }
  auto rect = [&](const std::string& name) {
    for (const auto& [n, b] : rects)
      if (n == name) return b;
    throw FigureError("box section: no patch '" + name + "'");
  };
  const double c = d.box.c, h = d.box.h;
  // Room around the box for the labels and dimension lines; equal aspect widens one range.
  ax.xlim = std::make_pair(std::min(all.y0, 0.0) - 0.16 * c, std::max(all.y1, 0.0) + 0.34 * c);
  ax.ylim = std::make_pair(std::min(all.z0, 0.0) - 1.2 * h, std::max(all.z1, 0.0) + 0.9 * h);
  // Centre lines through the elastic axis.
  const plot::Color axis_grey{0.35f, 0.35f, 0.35f};
  ax.ref_lines.push_back({plot::RefLine::Horizontal, 0.0, plot::LineStyle::DashDot, "", axis_grey});
  ax.ref_lines.push_back({plot::RefLine::Vertical, 0.0, plot::LineStyle::DashDot, "", axis_grey});
  fig.panels.push_back(ax);
  apply_axes_override(fig, o.axes);

  // Final limits and scale (px per length unit, the same in y and z), then the annotations.
  const plot::PanelGeometry g = plot::layout(fig).front();
  plot::Axes& a = fig.panels.front();
  a.xlim = std::make_pair(g.x0, g.x1);
  a.ylim = std::make_pair(g.y0, g.y1);
  const double k = g.width_px / (g.x1 - g.x0);
  const double px = 1.0 / k;  // one pixel in data units
  const plot::Color black{0, 0, 0};
  auto line = [&](std::vector<double> x, std::vector<double> y, double width = 0.9) {
    plot::Series s;
    s.x = std::move(x);
    s.y = std::move(y);
    s.color = black;
    s.line_width = width;
    a.series.push_back(std::move(s));
  };
  auto dot = [&](double x, double y) {
    plot::Series s;
    s.x = {x};
    s.y = {y};
    s.line = plot::LineStyle::None;
    s.marker = plot::Marker::Circle;
    s.marker_size = 4.5;
    s.color = black;
    a.series.push_back(std::move(s));
  };
  const double pt = 10.5;
  auto text_at = [&](double x, double y, const std::string& t, bool right_aligned = false, bool centred = false) {
    double w = text_width_estimate_px(t, pt) * px;
    double xx = right_aligned ? x - w : centred ? x - 0.5 * w : x;
    a.texts.push_back({xx, y, t, pt, black});
  };

  // Ply-angle annotations with leaders. Horizontal flanges: above and below, on the TE side.
  const Box2 top = rect("top flange"), bot = rect("bottom flange");
  const double yl = top.y0 + 0.25 * (top.y1 - top.y0);
  dot(yl, top.zc());
  line({yl, yl}, {top.zc(), top.z1 + 18 * px});
  text_at(yl + 4 * px, top.z1 + 24 * px, "0\\deg");
  dot(yl, bot.zc());
  line({yl, yl}, {bot.zc(), bot.z0 - 18 * px});
  text_at(yl + 4 * px, bot.z0 - 24 * px, "0\\deg");
  // Vertical flanges: outer halves outward, inner halves into the cell, in the lower half.
  const Box2 leo = rect("LE wall outer half"), lei = rect("LE wall inner half");
  const Box2 teo = rect("TE wall outer half"), tei = rect("TE wall inner half");
  const double zl = lei.z0 + 0.3 * (lei.z1 - lei.z0);
  dot(leo.yc(), zl);
  line({leo.yc(), leo.y1 + 22 * px}, {zl, zl});
  text_at(leo.y1 + 26 * px, zl, "0\\deg");
  dot(lei.yc(), zl);
  line({lei.yc(), lei.y0 - 22 * px}, {zl, zl});
  text_at(lei.y0 - 26 * px, zl, lam, true);
  dot(teo.yc(), zl);
  line({teo.yc(), teo.y0 - 22 * px}, {zl, zl});
  text_at(teo.y0 - 26 * px, zl, "0\\deg", true);
  dot(tei.yc(), zl);
  line({tei.yc(), tei.y1 + 22 * px}, {zl, zl});
  text_at(tei.y1 + 26 * px, zl, lam);

  // Leading and trailing edge sides.
  text_at(all.y1, all.z1 + 12 * px, "LE", true);
  text_at(all.y0, all.z1 + 12 * px, "TE");

  // Elastic axis.
  {
    plot::Series ea;
    ea.x = {0.0};
    ea.y = {0.0};
    ea.line = plot::LineStyle::None;
    ea.marker = plot::Marker::Plus;
    ea.marker_size = 16;
    ea.line_width = 2.0;
    ea.color = black;
    a.series.push_back(ea);
    ea.marker = plot::Marker::Circle;
    ea.marker_size = 6;
    a.series.push_back(ea);
    text_at(9 * px, 11 * px, "elastic axis");
  }

  // Dimension lines: c below the box, h beside the leading edge.
  const double zc_line = all.z0 - 0.55 * h - 28 * px;
  const double tick = 6 * px;
  line({all.y0, all.y1}, {zc_line, zc_line});
  line({all.y0, all.y0}, {zc_line - tick, zc_line + tick});
  line({all.y1, all.y1}, {zc_line - tick, zc_line + tick});
  line({all.y0, all.y0}, {all.z0 - 4 * px, zc_line - tick}, 0.6);
  line({all.y1, all.y1}, {all.z0 - 4 * px, zc_line - tick}, 0.6);
  const std::string ctext = "c = " + fmt::format("{:.4g}", c) + " " + u;
  text_at(0.5 * (all.y0 + all.y1), zc_line - 13 * px, ctext, false, true);
  const double yh_line = all.y1 + 0.11 * c + 40 * px;
  line({yh_line, yh_line}, {all.z0, all.z1});
  line({yh_line - tick, yh_line + tick}, {all.z0, all.z0});
  line({yh_line - tick, yh_line + tick}, {all.z1, all.z1});
  line({all.y1 + 4 * px, yh_line + tick}, {all.z1, all.z1}, 0.6);
  line({all.y1 + 4 * px, yh_line + tick}, {all.z0, all.z0}, 0.6);
  text_at(yh_line + 8 * px, all.zc() + (std::abs(all.zc()) < 12 * px ? 10 * px : 0.0), "h = " + fmt::format("{:.4g}", h) + " " + u);
  const std::string ttext = "t_1 = " + fmt::format("{:.4g}", d.box.t1) + " " + u + " (horizontal flanges),  t_2 = " + fmt::format("{:.4g}", d.box.t2) +
                            " " + u + " (vertical flanges, halves of t_2/2)";
  // Centre-line names: y_0 below the right end, z_0 beside the top.
  text_at(g.x1 - 6 * px, -10 * px, "y_0", true);
  a.texts.push_back({6 * px, g.y1 - 12 * px, "z_0", pt, black});
  text_at(0.5 * (all.y0 + all.y1), zc_line - 36 * px, ttext, false, true);

  // Key: fill swatches.
  const double sx = g.x0 + 14 * px, sy = g.y1 - 18 * px, s = 14 * px;
  for (int i = 0; i < 2; ++i) {
    plot::Polygon sw;
    const double y = sy - i * 22 * px;
    sw.x = {sx, sx + s, sx + s, sx};
    sw.y = {y - s / 2, y - s / 2, y + s / 2, y + s / 2};
    sw.fill = box_fill(i);
    sw.edge = black;
    a.polygons.push_back(sw);
    a.texts.push_back({sx + s + 6 * px, y, i == 0 ? std::string("0\\deg plies") : lam + " plies", pt, black});
  }
  return fig;
}

}  // namespace imra::figures
