#include "figures/fan_diagram.hpp"

#include <algorithm>
#include <cmath>

namespace imra::figures {

namespace {

// Rough width of a short label in pixels (DejaVu Sans averages ~0.6 em).
double text_width_px(const std::string& s, double pt) { return text_width_estimate_px(s, pt); }

std::vector<std::string> basis_labels(const nlohmann::json& results) {
  std::vector<std::string> out;
  if (results.contains("modal_basis") && results["modal_basis"].is_array())
    for (const auto& l : results["modal_basis"])
      if (l.is_string()) out.push_back(l.get<std::string>());
  return out;
}

}  // namespace

std::vector<int> n_per_rev_lines(double x1, double y1) {
  // Lines that stay below the top of the panel up to the nominal speed (or the end of the
  // axis), with half a rev to spare so that no label meets the top edge at the nominal speed.
  const double reach = std::min(x1, 1.0);
  const int n_max = reach > 0 ? static_cast<int>(std::floor(y1 / reach - 0.5 + 1e-9)) : 0;
  int step = 1;
  for (int s : {1, 2, 5, 10, 20, 50, 100}) {
    step = s;
    if (n_max / s <= 12) break;
  }
  std::vector<int> out;
  for (int n = step; n <= n_max; n += step) out.push_back(n);
  if (out.empty()) out.push_back(1);
  return out;
}

plot::Figure fan_diagram(const nlohmann::json& results, const FigureOptions& o, const std::string& what) {
  if (!results.contains("fan_plot")) throw FigureError(what + ": no 'fan_plot' data (the deck needs a FANPLOT card)");
  const nlohmann::json& fan = results["fan_plot"];
  const std::vector<double> speed = numbers(fan, "speed_ratio", what + ": fan_plot");
  const nlohmann::json& curves = member(fan, "curves", what + ": fan_plot");
  if (!curves.is_array() || curves.empty()) throw FigureError(what + ": fan_plot has no curves");

  const std::vector<std::string> basis = basis_labels(results);
  plot::Figure fig;
  apply_size(fig, Kind::Fan, o);
  const std::string title = results.value("title", std::string());
  fig.title = "Fan diagram" + (title.empty() ? std::string() : ": " + escape_markup(title));
  plot::Axes ax;
  ax.xlabel = "Rotor speed \\Omega/\\Omega_0";
  ax.ylabel = "Frequency \\omega/\\Omega_0";
  ax.legend = plot::Axes::Legend::Best;

  size_t shown = 0;
  for (size_t k = 0; k < curves.size(); ++k) {
    const std::string cwhat = what + ": fan_plot.curves[" + std::to_string(k) + "]";
    const nlohmann::json& c = curves[k];
    const nlohmann::json& lab = member(c, "label", cwhat);
    if (!lab.is_string()) throw FigureError(cwhat + ": label is not a string");
    const std::string label = lab.get<std::string>();
    if (!o.all_modes && !basis.empty() && std::find(basis.begin(), basis.end(), label) == basis.end()) continue;
    const std::vector<double> f = numbers(c, "frequency_per_rev", cwhat);
    if (f.size() != speed.size())
      throw FigureError(cwhat + " (" + label + "): " + std::to_string(f.size()) + " frequencies for " +
                        std::to_string(speed.size()) + " speeds");
    plot::Series s;
    s.label = mode_display_name(label);
    for (size_t i = 0; i < f.size(); ++i)
      if (std::isfinite(f[i]) && std::isfinite(speed[i])) {
        s.x.push_back(speed[i]);
        s.y.push_back(f[i]);
      }
    if (s.x.empty()) continue;  // the mode was not found at any speed
    s.marker = marker_cycle(shown);
    s.marker_size = 6;
    s.line_width = 1.8;
    ax.series.push_back(std::move(s));
    ++shown;
  }
  if (ax.series.empty())
    throw FigureError(what + ": no fan-plot curve to draw" +
                      (o.all_modes ? std::string() : std::string(" (none of the modal basis; try SELECT ALL)")));

  double nominal = 1.0;
  if (results.contains("modal_analysis") && results["modal_analysis"].contains("speed_ratio") &&
      results["modal_analysis"]["speed_ratio"].is_number())
    nominal = results["modal_analysis"]["speed_ratio"].get<double>();
  const double smin = *std::min_element(speed.begin(), speed.end());
  const double smax = *std::max_element(speed.begin(), speed.end());
  const bool show_nominal = nominal >= smin && nominal <= smax;
  if (show_nominal) ax.ref_lines.push_back({plot::RefLine::Vertical, nominal, plot::LineStyle::DashDot});
  // Frequencies start at zero on a fan diagram: an invisible line at 0 puts 0 in the range.
  ax.ref_lines.push_back({plot::RefLine::Horizontal, 0.0, plot::LineStyle::None});
  fig.panels.push_back(std::move(ax));
  apply_axes_override(fig, o.axes);

  // Fix the limits the layout chooses, then clip the n/rev lines to them.
  const plot::PanelGeometry g = plot::layout(fig).front();
  plot::Axes& a = fig.panels.front();
  a.xlim = std::make_pair(g.x0, g.x1);
  a.ylim = std::make_pair(std::max(0.0, g.y0), g.y1);
  const double x0 = g.x0, x1 = g.x1, y0 = std::max(0.0, g.y0), y1 = g.y1;
  const double px_x = g.width_px / (x1 - x0), px_y = g.height_px / (y1 - y0);  // px per data unit
  const plot::Color grey{0.45f, 0.45f, 0.45f};
  std::vector<plot::Series> lines;
  for (int n : n_per_rev_lines(x1, y1)) {
    const double xa = std::max(x0, y0 / n), xb = std::min(x1, y1 / n);
    if (!(xb > xa)) continue;
    plot::Series s;
    s.x = {xa, xb};
    s.y = {n * xa, n * xb};
    s.color = grey;
    s.line = plot::LineStyle::Dotted;
    s.line_width = 1.1;
    lines.push_back(std::move(s));
    const std::string text = std::to_string(n) + "/rev";
    const double w = text_width_px(text, 9.5) / px_x;
    plot::Text t{0, 0, text, 9.5, {0.35f, 0.35f, 0.35f}};
    if (xb >= x1 - 1e-12 * (x1 - x0)) {
      // Right edge: above the line, ending 6 px inside the frame.
      t.x = x1 - w - 6 / px_x;
      t.y = n * (t.x + w / 2) + 9 / px_y;
      if (t.y > y1 - 8 / px_y) t.y = n * (t.x + w / 2) - 9 / px_y;
    } else {
      // Top edge: right of where the line leaves the panel.
      t.x = xb + 4 / px_x;
      t.y = y1 - 10 / px_y;
      if (t.x + w > x1) t.x = xb - w - 4 / px_x;
    }
    a.texts.push_back(std::move(t));
  }
  // The nominal speed's label at the foot of its line (the n/rev labels use the top).
  if (show_nominal && nominal > x0 && nominal < x1) {
    const std::string text = "nominal speed";
    const double w = text_width_px(text, 9.5) / px_x;
    const double x = nominal + w + 10 / px_x < x1 ? nominal + 5 / px_x : nominal - w - 5 / px_x;
    a.texts.push_back({x, y0 + 12 / px_y, text, 9.5, {0.25f, 0.25f, 0.25f}});
  }
  // n/rev lines under the mode curves.
  lines.insert(lines.end(), a.series.begin(), a.series.end());
  a.series = std::move(lines);
  return fig;
}

}  // namespace imra::figures
