#include "figures/tip_response.hpp"

#include <cmath>
#include <fmt/format.h>

#include "plot/style.hpp"

namespace imra::figures {

plot::LineStyle case_line_style(std::size_t i) {
  static const plot::LineStyle s[] = {plot::LineStyle::Solid, plot::LineStyle::Dashed, plot::LineStyle::DashDot,
                                      plot::LineStyle::Dotted};
  return s[i % 4];
}

plot::Figure tip_response(const std::vector<ResultsCase>& cases, const FigureOptions& o) {
  if (cases.empty()) throw FigureError("a TIPRESP figure needs at least one results file");
  std::vector<TipResponse> data;
  for (const auto& c : cases) data.push_back(read_tip_response(*c.results, c.what));
  const std::vector<std::string> labels = case_labels(cases);

  plot::Figure fig;
  apply_size(fig, Kind::TipResponse, o);
  fig.rows = 3;
  fig.cols = 1;
  fig.share_x = true;
  // The advance ratio in the title when every case has the same one.
  bool same_mu = std::isfinite(data[0].advance_ratio);
  for (const auto& d : data) same_mu = same_mu && std::abs(d.advance_ratio - data[0].advance_ratio) < 1e-12;
  const std::string title = cases.size() == 1 ? cases[0].results->value("title", std::string()) : std::string();
  fig.title = "Blade tip response" + (same_mu ? ", \\mu = " + fmt::format("{:.4g}", data[0].advance_ratio) : std::string()) +
              (title.empty() ? std::string() : ": " + escape_markup(title));

  const char* ylabels[] = {"Lag  $v$_{tip}/$R$", "Flap  $w$_{tip}/$R$", "Torsion  \\phi_{tip} (deg)"};
  const bool legend = cases.size() > 1 || !cases[0].label.empty();
  for (int p = 0; p < 3; ++p) {
    plot::Axes ax;
    ax.ylabel = ylabels[p];
    ax.xlim = std::make_pair(0.0, 360.0);
    ax.xticks = {0, 90, 180, 270, 360};
    ax.legend = p == 0 && legend ? plot::Axes::Legend::Best : plot::Axes::Legend::None;
    if (p == 0 && cases.size() == 1)
      ax.title = (data[0].method.empty() ? std::string("periodic response") : escape_markup(data[0].method)) +
                 (data[0].converged ? ", converged" : ", NOT converged");
    for (size_t i = 0; i < data.size(); ++i) {
      const TipResponse& d = data[i];
      const std::vector<double>& q = p == 0 ? d.lag : p == 1 ? d.flap : d.torsion_deg;
      plot::Series s;
      s.x = d.psi_deg;
      s.y = q;
      // The response is periodic: the value at 0 closes the curve at 360 (the file excludes 360).
      s.x.push_back(d.psi_deg.front() + 360.0);
      s.y.push_back(q.front());
      if (p == 0 && legend) s.label = labels[i] + (d.converged ? std::string() : " (not converged)");
      s.line = case_line_style(i);
      s.color = plot::style::cycle_color(i);
      s.line_width = 1.8;
      ax.series.push_back(std::move(s));
    }
    if (p == 2) ax.xlabel = "Azimuth \\psi (deg)";
    fig.panels.push_back(std::move(ax));
  }
  apply_axes_override(fig, o.axes);
  return fig;
}

}  // namespace imra::figures
