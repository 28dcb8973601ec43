#include "figures/dynamic_stall_loop.hpp"

#include <cmath>
#include <stdexcept>
#include <numbers>
#include <fmt/format.h>

namespace imra::figures {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

aero::StaticNormalForce static_normal_force(const aero::AirfoilTable& table, double mach) {
  return [&table, mach](double a) {
    const aero::AirfoilCoefficients c = table.coefficients(a, mach);
    return c.cl * std::cos(a) + c.cd * std::sin(a);
  };
}

plot::Figure dynamic_stall_loop(const StallLoopData& d, const FigureOptions& o) {
  const aero::StaticNormalForce cn = static_normal_force(d.table, d.mach);
  aero::DynamicStallParameters p = d.parameters;
  p.cn_alpha = (cn(kDeg) - cn(-kDeg)) / (2 * kDeg);  // the table's slope at zero incidence
  if (!(p.cn_alpha > 0))
    throw FigureError("dynamic stall: the table " + d.table_name + " has no positive normal-force slope at alpha = 0");
  const double a0 = d.mean_deg - d.amplitude_deg - 2.0, a1 = d.mean_deg + d.amplitude_deg + 2.0;
  // The moment's centre-of-pressure law fitted to the table's static moment over the plotted range.
  const aero::StaticMoment cm = [&d](double a) { return aero::AirfoilCoefficients(d.table.coefficients(a, d.mach)).cm; };
  double residual = 0.0;
  try {
    p = aero::fit_centre_of_pressure(p, cn, cm, a0 * kDeg, a1 * kDeg, &residual);
  } catch (const std::invalid_argument& e) {
    throw FigureError("dynamic stall: table " + d.table_name + ": " + e.what());
  }
  const aero::PitchingLoop L =
      aero::pitching_airfoil(p, cn, d.mean_deg * kDeg, d.amplitude_deg * kDeg, d.k, 6, 2000);
  for (size_t i = 0; i < L.cn.size(); ++i)
    if (!std::isfinite(L.cn[i]) || !std::isfinite(L.cm[i]))
      throw FigureError("dynamic stall: the loop is not finite (table " + d.table_name + ")");

  plot::Figure fig;
  apply_size(fig, Kind::Stall, o);
  fig.rows = 2;
  fig.share_x = true;
  fig.title = "Dynamic stall loop: \\alpha = " + fmt_markup(d.mean_deg, 3) + " \\pm " + fmt_markup(d.amplitude_deg, 3) +
              " deg, k = " + fmt_markup(d.k, 3) + ", M = " + fmt_markup(d.mach, 3) + " (Leishman-Beddoes)";
  for (int panel = 0; panel < 2; ++panel) {
    plot::Axes ax;
    ax.ylabel = panel == 0 ? "Normal force c_n" : "Moment c_m (quarter chord)";
    if (panel == 1) ax.xlabel = "Angle of attack \\alpha (deg)";
    ax.legend = panel == 0 ? plot::Axes::Legend::UpperLeft : plot::Axes::Legend::LowerLeft;
    plot::Series stat;
    stat.label = "static (" + escape_markup(d.table_name) + ")" +
                 (panel == 1 ? "; c_p law fitted, residual " + fmt_markup(residual, 2) : std::string());
    for (double a = a0; a <= a1 + 1e-9; a += 0.1) {
      stat.x.push_back(a);
      const aero::AirfoilCoefficients c = d.table.coefficients(a * kDeg, d.mach);
      stat.y.push_back(panel == 0 ? cn(a * kDeg) : c.cm);
    }
    stat.line = plot::LineStyle::Dashed;
    stat.color = plot::Color{0.3f, 0.3f, 0.3f};
    stat.line_width = 1.6;
    plot::Series loop;
    loop.label = "dynamic, one cycle";
    for (size_t i = 0; i < L.alpha.size(); ++i) {
      loop.x.push_back(L.alpha[i] / kDeg);
      loop.y.push_back(panel == 0 ? L.cn[i] : L.cm[i]);
    }
    loop.x.push_back(loop.x.front()), loop.y.push_back(loop.y.front());  // closed
    loop.color = plot::Color{0.0f, 0.447f, 0.698f};
    loop.line_width = 2.0;
    ax.series = {stat, loop};
    ax.xlim = std::make_pair(a0, a1);
    fig.panels.push_back(std::move(ax));
  }
  apply_axes_override(fig, o.axes);
  return fig;
}

}  // namespace imra::figures
