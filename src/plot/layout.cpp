// Panel grid layout: limits and ticks per axis, margins from measured labels,
// alignment of boxes along rows and columns, and placement of axis texts.
#include "plot/layout.hpp"

#include <algorithm>
#include <cmath>

#include "plot/data_checks.hpp"
#include "plot/style.hpp"

namespace imra::plot {

double PanelGeometry::x_to_px(double x) const {
  const double t = xlog ? (std::log10(x) - std::log10(x0)) / (std::log10(x1) - std::log10(x0)) : (x - x0) / (x1 - x0);
  return left_px + t * width_px;
}

double PanelGeometry::y_to_px(double y) const {
  const double t = ylog ? (std::log10(y) - std::log10(y0)) / (std::log10(y1) - std::log10(y0)) : (y - y0) / (y1 - y0);
  return top_px + (1 - t) * height_px;
}

int tick_pixel(double p, double start, double length) {
  const double c = std::floor(p);
  return static_cast<int>(std::clamp(c, start, start + length - 1));
}

namespace {

using namespace style;

struct AxisPlan {
  double lo = 0, hi = 1;
  AxisTicks ticks;
};

struct Box {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool operator==(const Box&) const = default;
};

int target_ticks(double length_px, bool x_axis) {
  return std::clamp(static_cast<int>(std::lround(length_px / (x_axis ? 105.0 : 62.0))), 3, 8);
}

AxisTicks make_ticks(double lo, double hi, bool log, const std::vector<double>& given, int target) {
  if (!given.empty()) return explicit_ticks(given, lo, hi, log);
  return log ? log_ticks(lo, hi) : linear_ticks(lo, hi, target);
}

AxisPlan plan_axis(const Extent& e, const std::optional<std::pair<double, double>>& lim, bool log, bool pad,
                   const std::vector<double>& given, double length_px, bool x_axis) {
  AxisPlan a;
  const int target = target_ticks(length_px, x_axis);
  if (lim) {
    a.lo = lim->first;
    a.hi = lim->second;
  } else if (log) {
    std::tie(a.lo, a.hi) = log_limits(e.lo, e.hi);
  } else {
    std::tie(a.lo, a.hi) = nice_limits(e.lo, e.hi, pad, target);
  }
  a.ticks = make_ticks(a.lo, a.hi, log, given, target);
  return a;
}

// Widens one axis so that a data unit has the same length in x and y.
void equalise(AxisPlan& x, AxisPlan& y, const Axes& ax, const Box& b) {
  const double w = b.x1 - b.x0, h = b.y1 - b.y0;
  const double ux = (x.hi - x.lo) / w, uy = (y.hi - y.lo) / h;
  if (ux > uy) {
    const double c = (y.lo + y.hi) / 2, half = ux * h / 2;
    y.lo = c - half;
    y.hi = c + half;
    y.ticks = make_ticks(y.lo, y.hi, false, ax.yticks, target_ticks(h, false));
  } else {
    const double c = (x.lo + x.hi) / 2, half = uy * w / 2;
    x.lo = c - half;
    x.hi = c + half;
    x.ticks = make_ticks(x.lo, x.hi, false, ax.xticks, target_ticks(w, true));
  }
}

double max_width(TextRenderer& text, const std::vector<std::string>& labels, double pt) {
  double w = 0;
  for (const auto& s : labels) w = std::max(w, text.shape(s, pt).width);
  return w;
}

}  // namespace

FigurePlan plan_figure(const Figure& fig, TextRenderer& text) {
  validate_figure(fig);
  const int n = static_cast<int>(fig.panels.size());
  const double W = fig.width_px, H = fig.height_px;
  FigurePlan plan;
  plan.panels.resize(n);

  double top0 = 0;
  if (!fig.title.empty()) {
    TextBlock tb = text.shape(fig.title, kFigureTitlePt);
    top0 = kOuterPad + tb.height() + 2;
    plan.labels.push_back({tb, W / 2, double(kOuterPad), HAlign::Center, VAlign::Top});
  }
  const double cell_w = W / fig.cols, cell_h = (H - top0) / fig.rows;  // first guess only

  // Data extents; with share_x every panel uses the union and the first explicit xlim.
  std::vector<Extent> xe(n), ye(n);
  std::vector<std::optional<std::pair<double, double>>> xlim(n);
  for (int p = 0; p < n; ++p) {
    xe[p] = data_extent(fig.panels[p], true);
    ye[p] = data_extent(fig.panels[p], false);
    xlim[p] = fig.panels[p].xlim;
  }
  if (fig.share_x) {
    Extent all;
    std::optional<std::pair<double, double>> lim;
    for (int p = 0; p < n; ++p) {
      all.add(xe[p]);
      if (!lim) lim = fig.panels[p].xlim;
    }
    std::fill(xe.begin(), xe.end(), all);
    std::fill(xlim.begin(), xlim.end(), lim);
  }

  auto row_of = [&](int p) { return p / fig.cols; };
  auto col_of = [&](int p) { return p % fig.cols; };
  std::vector<bool> show_x(n);
  for (int p = 0; p < n; ++p) show_x[p] = !fig.share_x || p + fig.cols >= n;

  std::vector<Box> box(n);
  for (int p = 0; p < n; ++p) {
    const double cx = col_of(p) * cell_w, cy = top0 + row_of(p) * cell_h;
    box[p] = {int(cx + 80), int(cy + 30), int(cx + cell_w - 20), int(cy + cell_h - 60)};
  }

  std::vector<AxisPlan> xa(n), ya(n);
  std::vector<double> col_x(fig.cols);  // left edge of each column of panels
  std::vector<double> ylabel_h(n), xtick_h(n);
  for (int iter = 0; iter < 5; ++iter) {
    // Limits and ticks for the current box sizes.
    for (int p = 0; p < n; ++p) {
      const Axes& ax = fig.panels[p];
      const bool pad_x = ax.series.empty();
      xa[p] = plan_axis(xe[p], xlim[p], ax.xlog, pad_x, ax.xticks, box[p].x1 - box[p].x0, true);
      ya[p] = plan_axis(ye[p], ax.ylim, ax.ylog, true, ax.yticks, box[p].y1 - box[p].y0, false);
      if (ax.equal_aspect) equalise(xa[p], ya[p], ax, box[p]);
    }
    // Margins from measured labels.
    std::vector<double> left(n), right(n), top(n), bottom(n);
    for (int p = 0; p < n; ++p) {
      const Axes& ax = fig.panels[p];
      const double tick_h = text.shape("0", kTickLabelPt).height();
      const double ytick_w = max_width(text, ya[p].ticks.labels, kTickLabelPt);
      ylabel_h[p] = ax.ylabel.empty() ? 0 : text.shape(ax.ylabel, kAxisLabelPt).height();
      xtick_h[p] = 0;
      double last_half = 0;
      if (show_x[p]) {
        for (const auto& s : xa[p].ticks.labels) xtick_h[p] = std::max(xtick_h[p], text.shape(s, kTickLabelPt).height());
        if (!xa[p].ticks.labels.empty()) last_half = text.shape(xa[p].ticks.labels.back(), kTickLabelPt).width / 2;
      }
      double xlabel_h = show_x[p] && !ax.xlabel.empty() ? text.shape(ax.xlabel, kAxisLabelPt).height() : 0;
      if (show_x[p] && !xa[p].ticks.multiplier.empty())
        xlabel_h = std::max(xlabel_h, text.shape(xa[p].ticks.multiplier, kMultiplierPt).height());
      const double title_h = ax.title.empty() ? 0 : text.shape(ax.title, kPanelTitlePt).height();
      const double ymult_h =
          ya[p].ticks.multiplier.empty() ? 0 : text.shape(ya[p].ticks.multiplier, kMultiplierPt).height();
      const bool stacked_below = fig.share_x && row_of(p) > 0;

      left[p] = kOuterPad + (ylabel_h[p] > 0 ? ylabel_h[p] + kAxisLabelGap : 0) + ytick_w + kTickLabelGap + 1;
      right[p] = std::max<double>(kOuterPad, last_half + 2) + 1;
      const double edge = stacked_below ? kStackGap / 2.0 : double(kOuterPad);
      top[p] = edge + std::max({title_h > 0 ? title_h + kTitleGap : 0.0, tick_h / 2 + 2 - edge, ymult_h + 4}) + 1;
      bottom[p] = show_x[p] ? 1 + kTickLabelGap + xtick_h[p] + (xlabel_h > 0 ? kAxisLabelGap + xlabel_h : 0) + kOuterPad
                            : std::max(kStackGap / 2.0, tick_h / 2 + 2) + 1;
    }
    // Align boxes: one left/right margin per column, one top/bottom per row.
    std::vector<double> cl(fig.cols, 0), cr(fig.cols, 0), rt(fig.rows, 0), rb(fig.rows, 0);
    for (int p = 0; p < n; ++p) {
      cl[col_of(p)] = std::max(cl[col_of(p)], left[p]);
      cr[col_of(p)] = std::max(cr[col_of(p)], right[p]);
      rt[row_of(p)] = std::max(rt[row_of(p)], top[p]);
      rb[row_of(p)] = std::max(rb[row_of(p)], bottom[p]);
    }
    // Equal plot-area sizes: what the margins leave is shared evenly between rows (columns).
    double margins_w = 0, margins_h = 0;
    for (int c = 0; c < fig.cols; ++c) margins_w += cl[c] + cr[c];
    for (int r = 0; r < fig.rows; ++r) margins_h += rt[r] + rb[r];
    const double box_w = (W - margins_w) / fig.cols, box_h = (H - top0 - margins_h) / fig.rows;
    for (int c = 0; c < fig.cols; ++c) col_x[c] = c == 0 ? 0.0 : col_x[c - 1] + cl[c - 1] + box_w + cr[c - 1];
    std::vector<double> row_y(fig.rows);
    for (int r = 0; r < fig.rows; ++r) row_y[r] = r == 0 ? top0 : row_y[r - 1] + rt[r - 1] + box_h + rb[r - 1];
    std::vector<Box> next(n);
    for (int p = 0; p < n; ++p) {
      const int c = col_of(p), r = row_of(p);
      const double x0 = col_x[c] + cl[c], y0 = row_y[r] + rt[r];
      next[p] = {int(std::lround(x0)), int(std::lround(y0)), int(std::lround(x0 + box_w)),
                 int(std::lround(y0 + box_h))};
      if (next[p].x1 - next[p].x0 < 16 || next[p].y1 - next[p].y0 < 16)
        throw Error("plot: " + panel_name(fig.panels[p], p) + " leaves no room for the plot area in a " +
                    std::to_string(fig.width_px) + "x" + std::to_string(fig.height_px) +
                    " px figure; make the figure larger or use fewer panels");
    }
    const bool stable = next == box;
    box = next;
    if (stable && iter > 0) break;
  }

  // Final geometry and axis texts.
  for (int p = 0; p < n; ++p) {
    const Axes& ax = fig.panels[p];
    PanelPlan& pp = plan.panels[p];
    const Box& b = box[p];
    pp.geo = {double(b.x0), double(b.y0), double(b.x1 - b.x0), double(b.y1 - b.y0), xa[p].lo, xa[p].hi,
              ya[p].lo, ya[p].hi, ax.xlog, ax.ylog};
    pp.xticks = xa[p].ticks;
    pp.yticks = ya[p].ticks;
    const PanelGeometry& g = pp.geo;
    for (std::size_t i = 0; i < pp.yticks.major.size(); ++i) {
      if (pp.yticks.labels[i].empty()) continue;
      const int row = tick_pixel(g.y_to_px(pp.yticks.major[i]), g.top_px, g.height_px);
      pp.labels.push_back({text.shape(pp.yticks.labels[i], kTickLabelPt), g.left_px - 1 - kTickLabelGap, row + 0.5,
                           HAlign::Right, VAlign::CapCenter});
    }
    const double below_ticks = g.top_px + g.height_px + 1 + kTickLabelGap + xtick_h[p] + kAxisLabelGap;
    if (show_x[p]) {
      for (std::size_t i = 0; i < pp.xticks.major.size(); ++i) {
        if (pp.xticks.labels[i].empty()) continue;
        const int col = tick_pixel(g.x_to_px(pp.xticks.major[i]), g.left_px, g.width_px);
        pp.labels.push_back({text.shape(pp.xticks.labels[i], kTickLabelPt), col + 0.5,
                             g.top_px + g.height_px + 1 + kTickLabelGap, HAlign::Center, VAlign::Top});
      }
      if (!ax.xlabel.empty())
        pp.labels.push_back({text.shape(ax.xlabel, kAxisLabelPt), g.left_px + g.width_px / 2, below_ticks,
                             HAlign::Center, VAlign::Top});
      if (!pp.xticks.multiplier.empty())
        pp.labels.push_back({text.shape(pp.xticks.multiplier, kMultiplierPt), g.left_px + g.width_px, below_ticks,
                             HAlign::Right, VAlign::Top});
    }
    if (!ax.ylabel.empty())
      pp.labels.push_back({text.shape(ax.ylabel, kAxisLabelPt), col_x[col_of(p)] + kOuterPad,
                           g.top_px + g.height_px / 2, HAlign::Left, VAlign::Center, true});
    if (!ax.title.empty())
      pp.labels.push_back({text.shape(ax.title, kPanelTitlePt), g.left_px + g.width_px / 2,
                           g.top_px - 1 - kTitleGap, HAlign::Center, VAlign::Bottom});
    if (!pp.yticks.multiplier.empty())
      pp.labels.push_back({text.shape(pp.yticks.multiplier, kMultiplierPt), g.left_px, g.top_px - 3, HAlign::Left,
                           VAlign::Bottom});
  }
  return plan;
}

}  // namespace imra::plot
