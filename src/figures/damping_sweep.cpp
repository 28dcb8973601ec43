#include "figures/damping_sweep.hpp"

#include <algorithm>

#include "plot/style.hpp"

namespace imra::figures {

namespace {

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s.empty() ? "none" : s;
}

}  // namespace

plot::Figure damping_sweep(const std::vector<ResultsCase>& cases, const FigureOptions& o,
                           std::vector<std::string>* not_drawn) {
  if (cases.empty()) throw FigureError("a DAMPING figure needs at least one results file");
  const std::string mode = o.mode.empty() ? std::string(kDefaultDampingMode) : o.mode;
  std::vector<Sweep> sweeps;
  for (const auto& c : cases) sweeps.push_back(read_sweep(*c.results, c.what));
  for (size_t i = 1; i < sweeps.size(); ++i)
    if (sweeps[i].parameter != sweeps[0].parameter)
      throw FigureError("the sweeps are over different parameters: " + sweeps[0].parameter + " (" + cases[0].what +
                        ") and " + sweeps[i].parameter + " (" + cases[i].what + ")");
  const std::vector<std::string> labels = case_labels(cases);
  const bool several = cases.size() > 1;

  plot::Figure fig;
  apply_size(fig, Kind::Damping, o);
  const std::string name = mode_display_name(mode);
  const std::string title = several ? std::string() : cases[0].results->value("title", std::string());
  fig.title = (name != mode ? "Damping of the " + name + " mode" : "Damping of mode " + escape_markup(mode)) +
              (title.empty() ? std::string() : ": " + escape_markup(title));
  plot::Axes ax;
  ax.xlabel = sweep_axis_label(sweeps[0]);
  ax.ylabel = "Re \\eta, 1/rev";
  ax.legend = plot::Axes::Legend::Best;
  ax.ref_lines.push_back({plot::RefLine::Horizontal, 0.0, plot::LineStyle::Solid, "", {0.3f, 0.3f, 0.3f}});

  std::vector<std::string> notes;
  size_t drawn = 0;
  for (size_t i = 0; i < sweeps.size(); ++i) {
    const Sweep& s = sweeps[i];
    const std::vector<std::string> modes = s.modes();
    if (std::find(modes.begin(), modes.end(), mode) == modes.end() && !modes.empty())
      throw FigureError(cases[i].what + ": sweep: no exponent of mode " + mode +
                        " (the sweep's modes: " + joined(modes) + ")");
    std::vector<plot::Series> segments(1), lower(1);
    bool real_pair = false;
    for (size_t k = 0; k < s.points.size(); ++k) {
      const SweepPoint& p = s.points[k];
      if (!p.converged()) {
        notes.push_back((several ? labels[i] + ", " : std::string()) + sweep_value_text(s, p.value) + " (" +
                        escape_markup(p.status) + ")");
        if (!segments.back().x.empty()) segments.emplace_back(), lower.emplace_back();
        continue;
      }
      const Exponent* e = find_exponent(p, mode);
      if (!e)
        throw FigureError(cases[i].what + ": sweep.points[" + std::to_string(k) + "]: no exponent of mode " + mode +
                          " (a converged point has every mode of the sweep)");
      segments.back().x.push_back(p.value);
      segments.back().y.push_back(e->real);
      // Both members of the pair: they part where the frequency locks at k/2 per rev
      // (real multipliers) and the upper one decides the stability.
      lower.back().x.push_back(p.value);
      lower.back().y.push_back(e->lower());
      real_pair = real_pair || e->lower_real.has_value();
    }
    bool first = true;
    for (auto& seg : segments) {
      if (seg.x.empty()) continue;
      // The legend names each configuration once (a single run without a LABEL needs none).
      if (first && (several || !cases[i].label.empty())) seg.label = labels[i];
      first = false;
      seg.color = plot::style::cycle_color(i);
      seg.marker = marker_cycle(i);
      seg.marker_size = 8;
      seg.line_width = 1.6;
      drawn += seg.x.size();
      ax.series.push_back(std::move(seg));
    }
    bool first_lower = true;
    for (auto& seg : lower) {
      if (!real_pair || seg.x.empty()) continue;
      if (first_lower)
        seg.label = (several || !cases[i].label.empty() ? labels[i] + ", " : std::string()) +
                    "lower member of the real pair";
      first_lower = false;
      seg.color = plot::style::cycle_color(i);
      seg.line = plot::LineStyle::Dashed;
      seg.marker = plot::Marker::None;
      seg.line_width = 1.2;
      ax.series.push_back(std::move(seg));
    }
  }
  // Published points: black open markers of their own shapes, after the configurations' (so
  // the cycle of the curves keeps its colours), never joined.
  for (size_t i = 0; i < o.reference_points.size(); ++i) {
    const ReferencePoints& r = o.reference_points[i];
    plot::Series pts;
    pts.x = r.x;
    pts.y = r.y;
    pts.label = r.label;
    pts.color = {0.0f, 0.0f, 0.0f};
    pts.line = plot::LineStyle::None;
    pts.marker = marker_cycle(sweeps.size() + i);
    pts.marker_size = 11;
    pts.line_width = 1.6;
    ax.series.push_back(std::move(pts));
  }
  if (drawn == 0)
    throw FigureError((several ? std::string("the sweeps have") : cases[0].what + ": the sweep has") +
                      " no converged point to draw");
  ax.title = not_drawn_line(notes);
  pad_x_limits(ax, 0.03, false);
  fig.panels.push_back(std::move(ax));
  apply_axes_override(fig, o.axes);
  if (not_drawn) *not_drawn = std::move(notes);
  return fig;
}

}  // namespace imra::figures
