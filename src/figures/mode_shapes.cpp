#include "figures/mode_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "plot/style.hpp"

namespace imra::figures {

std::vector<ModeShape> read_mode_shapes(const nlohmann::json& results, bool all_modes, const std::string& what) {
  const nlohmann::json& modes = member(results, "modes", what);
  if (!modes.is_array()) throw FigureError(what + ": 'modes' is not an array");
  std::vector<ModeShape> out;
  for (size_t k = 0; k < modes.size(); ++k) {
    const nlohmann::json& m = modes[k];
    const std::string mwhat = what + ": modes[" + std::to_string(k) + "]";
    const bool in_basis = m.value("in_basis", false);
    if (!all_modes && !in_basis) continue;
    ModeShape s;
    const nlohmann::json& label = member(m, "label", mwhat);
    if (!label.is_string()) throw FigureError(mwhat + ": label is not a string");
    s.label = label.get<std::string>();
    s.kind = m.value("kind", std::string());
    const nlohmann::json& f = member(m, "frequency_per_rev", mwhat);
    s.frequency_per_rev = f.is_number() ? f.get<double>() : std::nan("");
    const nlohmann::json& shape = member(m, "shape", mwhat + " (" + s.label + ")");
    const std::string swhat = mwhat + " (" + s.label + ").shape";
    s.x = numbers(shape, "x", swhat);
    s.v = numbers(shape, "v", swhat);
    s.w = numbers(shape, "w", swhat);
    s.phi = numbers(shape, "phi", swhat);
    if (s.x.empty() || s.v.size() != s.x.size() || s.w.size() != s.x.size() || s.phi.size() != s.x.size())
      throw FigureError(swhat + ": x, v, w and phi must have the same, nonzero length");
    out.push_back(std::move(s));
  }
  if (out.empty())
    throw FigureError(what + (all_modes ? ": no modes" : ": no mode of the modal basis (in_basis) to draw"));
  return out;
}

ModeShape normalised(const ModeShape& m) {
  double big = 0.0, signed_big = 0.0;
  for (const auto* c : {&m.v, &m.w, &m.phi})
    for (double q : *c) {
      if (!std::isfinite(q)) throw FigureError("mode " + m.label + ": shape has a non-finite value");
      if (std::abs(q) > big) {
        big = std::abs(q);
        signed_big = q;
      }
    }
  if (!(big > 0)) throw FigureError("mode " + m.label + ": shape is zero everywhere");
  const double s = (signed_big > 0 ? 1.0 : -1.0) / big;
  ModeShape out = m;
  for (auto* c : {&out.v, &out.w, &out.phi})
    for (double& q : *c) q *= s;
  return out;
}

namespace {

// Display curve through the nodal values: natural cubic spline, per_interval samples per element.
std::vector<std::pair<double, double>> spline_samples(const std::vector<double>& x, const std::vector<double>& y,
                                                      int per_interval) {
  const size_t n = x.size();
  std::vector<std::pair<double, double>> out;
  if (n < 3) {
    for (size_t i = 0; i < n; ++i) out.emplace_back(x[i], y[i]);
    return out;
  }
  // Natural cubic spline: second derivatives M from the tridiagonal system (Thomas algorithm).
  std::vector<double> h(n - 1), m(n, 0.0);
  for (size_t i = 0; i + 1 < n; ++i) {
    h[i] = x[i + 1] - x[i];
    if (!(h[i] > 0)) throw FigureError("mode shape: node stations are not increasing");
  }
  std::vector<double> diag(n, 1.0), rhs(n, 0.0), upper(n, 0.0), lower(n, 0.0);
  for (size_t i = 1; i + 1 < n; ++i) {
    lower[i] = h[i - 1];
    diag[i] = 2 * (h[i - 1] + h[i]);
    upper[i] = h[i];
    rhs[i] = 6 * ((y[i + 1] - y[i]) / h[i] - (y[i] - y[i - 1]) / h[i - 1]);
  }
  for (size_t i = 1; i < n; ++i) {
    const double w = lower[i] / diag[i - 1];
    diag[i] -= w * upper[i - 1];
    rhs[i] -= w * rhs[i - 1];
  }
  m[n - 1] = rhs[n - 1] / diag[n - 1];
  for (size_t i = n - 1; i-- > 0;) m[i] = (rhs[i] - upper[i] * m[i + 1]) / diag[i];
  for (size_t i = 0; i + 1 < n; ++i) {
    for (int k = 0; k < per_interval; ++k) {
      const double t = static_cast<double>(k) / per_interval, a = 1 - t;
      const double v =
          a * y[i] + t * y[i + 1] + ((a * a * a - a) * m[i] + (t * t * t - t) * m[i + 1]) * h[i] * h[i] / 6;
      out.emplace_back(x[i] + t * h[i], v);
    }
  }
  out.emplace_back(x[n - 1], y[n - 1]);
  return out;
}

}  // namespace

plot::Figure mode_shapes(const nlohmann::json& results, const FigureOptions& o, const std::string& what) {
  const std::vector<ModeShape> modes = read_mode_shapes(results, o.all_modes, what);
  plot::Figure fig;
  apply_size(fig, Kind::Modes, o);
  fig.rows = 3;
  fig.cols = 1;
  fig.share_x = true;
  const std::string title = results.value("title", std::string());
  fig.title = "Coupled mode shapes" + (title.empty() ? std::string() : ": " + escape_markup(title));
  struct PanelDef {
    const char* kind;
    const char* ylabel;
  };
  const PanelDef defs[] = {
      {"lag", "Lag  v/q_{max}"}, {"flap", "Flap  w/q_{max}"}, {"torsion", "Torsion  \\phi/q_{max}"}};
  // Line style by order within a kind (1st solid, 2nd dashed, ...), colour and marker by mode.
  const plot::LineStyle styles[] = {plot::LineStyle::Solid, plot::LineStyle::Dashed, plot::LineStyle::DashDot,
                                    plot::LineStyle::Dotted};
  std::vector<ModeShape> scaled;
  for (const auto& m : modes) scaled.push_back(normalised(m));
  for (int p = 0; p < 3; ++p) {
    plot::Axes ax;
    if (p == 0)
      ax.title =
          "each mode scaled so that q_{max} = max(|v|, |w|, |\\phi|) = 1; lines: cubic spline through the nodes "
          "(markers)";
    ax.ylabel = defs[p].ylabel;
    if (p == 2) ax.xlabel = "Radial station x/R";
    ax.legend = plot::Axes::Legend::Best;
    ax.ylim = std::make_pair(-1.1, 1.1);
    ax.yticks = {-1.0, -0.5, 0.0, 0.5, 1.0};
    ax.ref_lines.push_back({plot::RefLine::Horizontal, 0.0, plot::LineStyle::Solid, "", {0.6f, 0.6f, 0.6f}});
    std::vector<plot::Series> lines, marks;
    int order_in_kind = 0;
    for (size_t i = 0; i < scaled.size(); ++i) {
      const ModeShape& m = scaled[i];
      const std::vector<double>& q = p == 0 ? m.v : p == 1 ? m.w : m.phi;
      double big = 0;
      for (double v : q) big = std::max(big, std::abs(v));
      const bool own = m.kind == defs[p].kind;
      if (big < 1e-6 && !own) continue;  // an uncoupled mode has nothing here
      const plot::Color colour = plot::style::cycle_color(i);
      plot::Series s;
      for (const auto& [x, v] : spline_samples(m.x, q, 16)) {
        s.x.push_back(x);
        s.y.push_back(v);
      }
      // Each mode is named in the panel of its own kind; the same colour and marker elsewhere.
      if (own)
        s.label = mode_display_name(m.label) +
                  (std::isfinite(m.frequency_per_rev) ? ", " + fmt::format("{:.3g}", m.frequency_per_rev) + "/rev" : std::string());
      s.line = own ? styles[order_in_kind++ % 4] : plot::LineStyle::Dotted;
      s.color = colour;
      s.line_width = 1.7;
      lines.push_back(std::move(s));
      plot::Series k;
      k.x = m.x;
      k.y = q;
      k.line = plot::LineStyle::None;
      k.marker = marker_cycle(i);
      k.marker_size = 6;
      k.color = colour;
      marks.push_back(std::move(k));
    }
    ax.series = std::move(lines);
    for (auto& k : marks) ax.series.push_back(std::move(k));
    fig.panels.push_back(std::move(ax));
  }
  apply_axes_override(fig, o.axes);
  return fig;
}

}  // namespace imra::figures
