#include "figures/hub_loads.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "figures/forward_flight_data.hpp"
#include "plot/style.hpp"

namespace imra::figures {

plot::Figure hub_loads_figure(const nlohmann::json& results, const FigureOptions& o, const std::string& what) {
  const HubLoadsData d = read_hub_loads(results, what);
  plot::Figure fig;
  apply_size(fig, Kind::HubLoads, o);
  fig.rows = 3;
  fig.cols = 1;
  const std::string title = results.value("title", std::string());
  fig.title = "Root and hub loads, " + std::to_string(d.blades) + " blades" +
              (title.empty() ? std::string() : ": " + escape_markup(title));
  // Root loads over the azimuth: forces, then moments (the value at 0 closes the curve at 360).
  const char* names[6] = {"$F$_{x} (radial)", "$F$_{y} (in plane)", "$F$_{z} (vertical)",
                          "$M$_{x} (pitch)",  "$M$_{y} (flap)",     "$M$_{z} (lag)"};
  for (int p = 0; p < 2; ++p) {
    plot::Axes ax;
    ax.ylabel = p == 0 ? "Root force (coefficient)" : "Root moment (coefficient)";
    ax.title = p == 0 ? "one blade, rotating frame" : "";
    ax.xlim = std::make_pair(0.0, 360.0);
    ax.xticks = {0, 90, 180, 270, 360};
    ax.xlabel = "Azimuth \\psi (deg)";
    for (int c = 0; c < 3; ++c) {
      plot::Series s;
      s.x = d.psi_deg;
      s.y = d.root[static_cast<size_t>(3 * p + c)];
      s.x.push_back(d.psi_deg.front() + 360.0);
      s.y.push_back(s.y.front());
      s.label = names[3 * p + c];
      s.color = plot::style::cycle_color(static_cast<size_t>(c));
      s.line_width = 1.8;
      ax.series.push_back(std::move(s));
    }
    fig.panels.push_back(std::move(ax));
  }
  // Bar chart: per component (x = 1..6), one bar per pN/rev harmonic side by side.
  plot::Axes bars;
  bars.title = "hub loads, shaft frame: amplitude of the pN/rev harmonics";
  bars.xlabel = "component: 1 C_{H}, 2 C_{Y}, 3 C_{T}, 4 C_{Mx}, 5 C_{My}, 6 C_{Mz}";
  bars.ylabel = "Amplitude (coefficient)";
  bars.xlim = std::make_pair(0.4, 6.6);
  bars.xticks = {1, 2, 3, 4, 5, 6};
  const size_t H = d.harmonics.size();
  const double width = 0.8 / static_cast<double>(std::max<size_t>(H, 1));
  double top = 0.0;
  for (size_t k = 0; k < H; ++k) {
    const plot::Color c = plot::style::cycle_color(k);
    for (int i = 0; i < 6; ++i) {
      const double x0 = 1 + i - 0.4 + width * static_cast<double>(k), a = d.harmonics[k].amplitude[static_cast<size_t>(i)];
      top = std::max(top, a);
      plot::Polygon r;
      r.x = {x0, x0 + width, x0 + width, x0};
      r.y = {0.0, 0.0, a, a};
      r.fill = c;
      r.edge = c;
      bars.polygons.push_back(std::move(r));
    }
    // A legend entry for the harmonic (a line of its colour; the bars carry no label).
    plot::Series s;
    s.x = {0.0};
    s.y = {0.0};
    s.line = plot::LineStyle::None;
    s.marker = plot::Marker::Square;
    s.color = c;
    s.label = std::to_string(d.harmonics[k].order) + "/rev";
    bars.series.push_back(std::move(s));
  }
  bars.ylim = std::make_pair(0.0, top > 0 ? 1.1 * top : 1.0);
  bars.legend = plot::Axes::Legend::UpperRight;
  fig.panels.push_back(std::move(bars));
  apply_axes_override(fig, o.axes);
  return fig;
}

}  // namespace imra::figures
