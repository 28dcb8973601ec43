#include "figures/validation_overlay.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <regex>

#include "plot/style.hpp"
#include "validation/reference_table.hpp"
#include "validation/validation_case.hpp"

namespace imra::figures {

ValidationOverlayData read_validation_overlay(const std::string& case_dir, const std::string& ref_dir) {
  ValidationOverlayData d;
  validation::ValidationCase vc;
  try {
    vc = validation::read_validation_case(case_dir);
  } catch (const std::exception& e) {
    throw FigureError(std::string("validation case: ") + e.what());
  }
  d.title = vc.title;
  static const std::regex re(R"(^fan_plot\.curves\[([A-Za-z0-9_]+)\]\.frequency_per_rev\[([0-9]+)\]$)");
  std::map<std::string, validation::ReferenceTable> tables;
  for (const auto& k : vc.checks) {
    std::smatch m;
    if (k.kind != validation::Check::Kind::Reference || !std::regex_match(k.quantity, m, re)) continue;
    if (!tables.count(k.table)) {
      try {
        tables.emplace(k.table, validation::read_reference_table(ref_dir, k.table));
      } catch (const std::exception& e) {
        throw FigureError(std::string("reference table: ") + e.what());
      }
      d.tables.push_back(k.table);
    }
    const auto& t = tables.at(k.table);
    auto it = t.values.find(k.id);
    if (it == t.values.end())
      throw FigureError(case_dir + "/case.txt:" + std::to_string(k.line) + ": no id '" + k.id +
                        "' in reference table " + k.table);
    ReferencePoint p;
    p.curve = m[1];
    p.index = std::stoi(m[2]);
    p.value = it->second.value;
    p.relative = k.tolerance.relative;
    p.tolerance = k.tolerance.value;  // a fraction when relative (parse_tolerance divides by 100)
    p.tolerance_text = k.tolerance.text;
    d.points.push_back(p);
  }
  if (d.points.empty())
    throw FigureError(case_dir +
                      "/case.txt: no check on a fan-plot frequency (fan_plot.curves[LABEL].frequency_per_rev[i])");
  d.reference_label = d.tables.size() == 1 ? "reference: " + escape_markup(d.tables.front()) : "reference values";
  return d;
}

plot::Figure validation_overlay(const nlohmann::json& results, const ValidationOverlayData& d, const FigureOptions& o,
                                const std::string& what) {
  if (d.points.empty()) throw FigureError("validation overlay: no reference points");
  if (!results.contains("fan_plot")) throw FigureError(what + ": no 'fan_plot' data (the deck needs a FANPLOT card)");
  const nlohmann::json& fan = results["fan_plot"];
  const std::vector<double> speed = numbers(fan, "speed_ratio", what + ": fan_plot");
  const nlohmann::json& curves = member(fan, "curves", what + ": fan_plot");
  auto curve = [&](const std::string& label) {
    for (const auto& c : curves)
      if (c.value("label", std::string()) == label)
        return numbers(c, "frequency_per_rev", what + ": fan_plot.curves[" + label + "]");
    throw FigureError(what + ": fan_plot has no curve " + label + " (named by the validation case)");
  };

  // Curves in the order the case first names them.
  std::vector<std::string> order;
  for (const auto& p : d.points)
    if (std::find(order.begin(), order.end(), p.curve) == order.end()) order.push_back(p.curve);

  plot::Figure fig;
  apply_size(fig, Kind::Valid, o);
  fig.rows = 2;
  fig.cols = 1;
  fig.share_x = true;
  fig.title = escape_markup(d.title);
  plot::Axes top, dev;
  top.xlabel = dev.xlabel = "Rotor speed \\Omega/\\Omega_0";
  top.ylabel = "Frequency \\omega/\\Omega_0";
  top.legend = plot::Axes::Legend::Best;
  dev.ylabel = "Deviation from reference (%)";
  dev.legend = plot::Axes::Legend::Best;
  dev.ref_lines.push_back({plot::RefLine::Horizontal, 0.0, plot::LineStyle::Solid, "", {0.4f, 0.4f, 0.4f}});

  std::vector<plot::Series> markers, deviations;
  // Tolerance groups: tolerance text -> (x -> band half-width in %), and the curves in it.
  std::map<std::string, std::map<double, double>> bands;
  std::map<std::string, std::vector<std::string>> band_curves;
  for (size_t ci = 0; ci < order.size(); ++ci) {
    const std::string& label = order[ci];
    const std::vector<double> f = curve(label);
    if (f.size() != speed.size()) throw FigureError(what + ": fan_plot.curves[" + label + "] has the wrong length");
    const plot::Color colour = plot::style::cycle_color(ci);
    plot::Series line;
    line.label = "IMRA, " + mode_display_name(label);
    line.color = colour;
    line.line_width = 1.8;
    for (size_t i = 0; i < f.size(); ++i)
      if (std::isfinite(f[i])) {
        line.x.push_back(speed[i]);
        line.y.push_back(f[i]);
      }
    if (line.x.empty()) throw FigureError(what + ": fan_plot.curves[" + label + "] has no finite value");
    top.series.push_back(std::move(line));

    std::vector<ReferencePoint> pts;
    for (const auto& p : d.points)
      if (p.curve == label) pts.push_back(p);
    std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.index < b.index; });
    plot::Series ref, devs;
    ref.line = plot::LineStyle::None;
    ref.marker = plot::Marker::Circle;
    ref.marker_size = 7;
    ref.color = plot::Color{0, 0, 0};
    devs.color = colour;
    devs.marker = marker_cycle(ci);
    devs.marker_size = 6;
    devs.line_width = 1.2;
    for (const auto& p : pts) {
      if (p.index < 0 || p.index >= static_cast<int>(speed.size()))
        throw FigureError(what + ": fan_plot has no speed index " + std::to_string(p.index) + " (named for " + label +
                          ")");
      const double x = speed[static_cast<size_t>(p.index)];
      const double half = p.relative ? p.tolerance * std::abs(p.value) : p.tolerance;
      ref.x.push_back(x);
      ref.y.push_back(p.value);
      ref.band_low.push_back(p.value - half);
      ref.band_high.push_back(p.value + half);
      const double c = f[static_cast<size_t>(p.index)];
      if (std::isfinite(c) && p.value != 0) {
        devs.x.push_back(x);
        devs.y.push_back(100.0 * (c - p.value) / std::abs(p.value));
      }
      const double half_pct = p.value != 0 ? 100.0 * half / std::abs(p.value) : 0.0;
      auto& b = bands[p.tolerance_text];
      b[x] = b.count(x) ? std::min(b[x], half_pct) : half_pct;
      auto& bc = band_curves[p.tolerance_text];
      if (std::find(bc.begin(), bc.end(), label) == bc.end()) bc.push_back(label);
    }
    if (markers.empty()) ref.label = d.reference_label;
    markers.push_back(std::move(ref));
    if (!devs.x.empty()) deviations.push_back(std::move(devs));
  }
  // Reference markers on top of the computed lines.
  for (auto& m : markers) top.series.push_back(std::move(m));

  // Bands, widest first, then the deviations.
  std::vector<std::pair<double, std::string>> by_width;
  for (const auto& [text, b] : bands) {
    double w = 0;
    for (const auto& [x, v] : b) w = std::max(w, v);
    by_width.emplace_back(-w, text);
  }
  std::sort(by_width.begin(), by_width.end());
  // Nested bands, widest and lightest first, so each tolerance shows as its own shade.
  const float greys[] = {0.62f, 0.30f, 0.10f};
  size_t band_no = 0;
  for (const auto& [negw, text] : by_width) {
    plot::Series band;
    std::string names;
    for (const auto& c : band_curves[text]) names += (names.empty() ? "" : ", ") + mode_display_name(c);
    band.label = "tolerance \\pm" + (text.back() == '%' ? text.substr(0, text.size() - 1) + " %" : text) + ": " + names;
    band.line = plot::LineStyle::None;
    const float grey = greys[std::min<size_t>(band_no++, 2)];
    band.color = plot::Color{grey, grey, grey};
    for (const auto& [x, v] : bands[text]) {
      band.x.push_back(x);
      band.y.push_back(0.0);
      band.band_low.push_back(-v);
      band.band_high.push_back(v);
    }
    if (band.x.size() == 1) {  // a band needs two points: give a lone point a short width
      const double x = band.x[0], hw = 0.01 * std::max(1.0, std::abs(x));
      band.x = {x - hw, x + hw};
      band.y = {0.0, 0.0};
      band.band_low = {band.band_low[0], band.band_low[0]};
      band.band_high = {band.band_high[0], band.band_high[0]};
    }
    dev.series.push_back(std::move(band));
  }
  for (auto& s : deviations) dev.series.push_back(std::move(s));
  fig.panels.push_back(std::move(top));
  fig.panels.push_back(std::move(dev));
  apply_axes_override(fig, o.axes);
  return fig;
}

}  // namespace imra::figures
