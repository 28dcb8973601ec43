// Figure validation with precise messages, and data extents.
#include "plot/data_checks.hpp"

#include <cmath>
#include <fmt/format.h>

namespace imra::plot {
namespace {

std::string number(double v) { return fmt::format("{:.6g}", v); }

std::string series_name(const Series& s, std::size_t index) {
  return "series " + std::to_string(index + 1) + (s.label.empty() ? "" : " (\"" + s.label + "\")");
}

// Checks one coordinate array: finite everywhere and positive on a log axis.
void check_values(const std::vector<double>& v, const std::string& where, const char* name, bool log) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i]))
      throw Error("plot: " + where + ": " + name + "[" + std::to_string(i) + "] is not finite (" + number(v[i]) +
                  "); remove or replace NaN/Inf values before plotting");
    if (log && v[i] <= 0)
      throw Error("plot: " + where + ": " + name + "[" + std::to_string(i) + "] = " + number(v[i]) +
                  " cannot be shown on a logarithmic axis (values must be > 0)");
  }
}

void check_limits(const std::optional<std::pair<double, double>>& lim, const std::string& where, const char* axis,
                  bool log) {
  if (!lim) return;
  const auto [a, b] = *lim;
  if (!std::isfinite(a) || !std::isfinite(b) || !(b > a))
    throw Error("plot: " + where + ": " + axis + "lim (" + number(a) + ", " + number(b) +
                ") must be finite with the first value below the second");
  if (log && a <= 0)
    throw Error("plot: " + where + ": " + axis + "lim starts at " + number(a) + " but the axis is logarithmic");
}

}  // namespace

void Extent::add(double v) {
  if (!any) {
    lo = hi = v;
    any = true;
  } else {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
}

void Extent::add(const Extent& e) {
  if (!e.any) return;
  add(e.lo);
  add(e.hi);
}

std::string panel_name(const Axes& axes, std::size_t index) {
  return "panel " + std::to_string(index + 1) + (axes.title.empty() ? "" : " (\"" + axes.title + "\")");
}

void validate_figure(const Figure& fig) {
  if (fig.width_px < 64 || fig.height_px < 64 || fig.width_px > 8000 || fig.height_px > 8000)
    throw Error("plot: figure size " + std::to_string(fig.width_px) + "x" + std::to_string(fig.height_px) +
                " px is outside 64..8000 px");
  if (fig.rows < 1 || fig.cols < 1) throw Error("plot: figure grid must have at least 1 row and 1 column");
  if (fig.panels.empty()) throw Error("plot: figure has no panels (nothing to plot)");
  if (fig.panels.size() > static_cast<std::size_t>(fig.rows) * fig.cols)
    throw Error("plot: figure has " + std::to_string(fig.panels.size()) + " panels but a " + std::to_string(fig.rows) +
                "x" + std::to_string(fig.cols) + " grid");
  for (std::size_t p = 0; p < fig.panels.size(); ++p) {
    const Axes& ax = fig.panels[p];
    const std::string pname = panel_name(ax, p);
    if (fig.share_x && ax.xlog != fig.panels[0].xlog)
      throw Error("plot: " + pname + ": share_x needs the same linear/log x axis on every panel");
    check_limits(ax.xlim, pname, "x", ax.xlog);
    check_limits(ax.ylim, pname, "y", ax.ylog);
    if (ax.equal_aspect && (ax.xlog || ax.ylog))
      throw Error("plot: " + pname + ": equal_aspect cannot be combined with a logarithmic axis");
    for (std::size_t i = 0; i < ax.series.size(); ++i) {
      const Series& s = ax.series[i];
      const std::string where = pname + ", " + series_name(s, i);
      if (s.x.empty()) throw Error("plot: " + where + " has no points (empty data)");
      if (s.x.size() != s.y.size())
        throw Error("plot: " + where + " has " + std::to_string(s.x.size()) + " x values but " +
                    std::to_string(s.y.size()) + " y values");
      if (s.band_low.size() != s.band_high.size() || (!s.band_low.empty() && s.band_low.size() != s.x.size()))
        throw Error("plot: " + where + ": band_low and band_high must both be empty or both have " +
                    std::to_string(s.x.size()) + " values like x");
      if (!(s.line_width >= 0) || !std::isfinite(s.line_width) || !(s.marker_size >= 0) ||
          !std::isfinite(s.marker_size))
        throw Error("plot: " + where + ": line_width and marker_size must be finite and >= 0");
      check_values(s.x, where, "x", ax.xlog);
      check_values(s.y, where, "y", ax.ylog);
      check_values(s.band_low, where, "band_low", ax.ylog);
      check_values(s.band_high, where, "band_high", ax.ylog);
    }
    for (std::size_t i = 0; i < ax.polygons.size(); ++i) {
      const Polygon& poly = ax.polygons[i];
      const std::string where = pname + ", polygon " + std::to_string(i + 1);
      if (poly.x.size() < 3 || poly.x.size() != poly.y.size())
        throw Error("plot: " + where + " needs at least 3 points and as many y values as x values");
      check_values(poly.x, where, "x", ax.xlog);
      check_values(poly.y, where, "y", ax.ylog);
    }
    for (std::size_t i = 0; i < ax.ref_lines.size(); ++i) {
      const RefLine& r = ax.ref_lines[i];
      const bool log = r.kind == RefLine::Horizontal ? ax.ylog : ax.xlog;
      check_values({r.value}, pname + ", reference line " + std::to_string(i + 1), "value", log);
    }
    for (std::size_t i = 0; i < ax.texts.size(); ++i) {
      const Text& t = ax.texts[i];
      const std::string where = pname + ", text " + std::to_string(i + 1);
      check_values({t.x}, where, "x", ax.xlog);
      check_values({t.y}, where, "y", ax.ylog);
      if (!(t.size_pt > 0 && t.size_pt < 200)) throw Error("plot: " + where + ": size_pt must be in (0, 200)");
    }
    for (const auto* ticks : {&ax.xticks, &ax.yticks}) {
      const bool log = ticks == &ax.xticks ? ax.xlog : ax.ylog;
      check_values(*ticks, pname, ticks == &ax.xticks ? "xticks" : "yticks", log);
    }
  }
  // Every axis needs something to set its range.
  for (std::size_t p = 0; p < fig.panels.size(); ++p) {
    const Axes& ax = fig.panels[p];
    bool has_x = ax.xlim.has_value() || data_extent(ax, true).any;
    if (fig.share_x)
      for (const auto& other : fig.panels) has_x = has_x || other.xlim.has_value() || data_extent(other, true).any;
    const bool has_y = ax.ylim.has_value() || data_extent(ax, false).any;
    if (!has_x || !has_y)
      throw Error("plot: " + panel_name(ax, p) +
                  " has nothing to plot (no series, polygons or reference lines, and no limits): empty data");
  }
}

Extent data_extent(const Axes& ax, bool x_axis) {
  Extent e;
  for (const auto& s : ax.series) {
    for (double v : x_axis ? s.x : s.y) e.add(v);
    if (!x_axis) {
      for (double v : s.band_low) e.add(v);
      for (double v : s.band_high) e.add(v);
    }
  }
  for (const auto& p : ax.polygons)
    for (double v : x_axis ? p.x : p.y) e.add(v);
  for (const auto& r : ax.ref_lines)
    if ((r.kind == RefLine::Vertical) == x_axis) e.add(r.value);
  return e;
}

}  // namespace imra::plot
