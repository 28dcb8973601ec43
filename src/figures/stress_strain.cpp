#include "figures/stress_strain.hpp"

#include <cmath>
#include <stdexcept>
#include <fmt/format.h>

#include "structure/stress_strain_law.hpp"

namespace imra::figures {

plot::Figure stress_strain(const ShearLawData& d, const FigureOptions& o) {
  if (!(d.s1 > 0) || !std::isfinite(d.s1)) throw FigureError("shear law: S1 = " + fmt::format("{:.4g}", d.s1) + " must be > 0");
  if (d.table.empty()) throw FigureError("shear law: the table " + d.table_name + " has no SHEARTB pairs");
  std::optional<structure::TabulatedShearLaw> law;
  try {
    law.emplace(d.table);
  } catch (const std::invalid_argument& e) {
    throw FigureError("shear law table " + d.table_name + ": " + e.what());
  }
  const double gmax = d.gamma_max > 0 ? d.gamma_max : law->strains().back();
  if (!(gmax > 0)) throw FigureError("shear law table " + d.table_name + ": the largest strain is 0");

  // The tabulated law is piecewise linear between its nodes: draw the nodes up
  // to gmax and the law's value at gmax itself.
  plot::Series tab;
  tab.label = "tabulated nonlinear law (" +
              (d.table_name.empty() ? std::string() : escape_markup(d.table_name) + ", ") +
              std::to_string(d.table.size()) + " SHEARTB points)";
  for (double g : law->strains()) {
    if (g >= gmax) break;
    tab.x.push_back(100.0 * g);
    tab.y.push_back((*law)(g));
  }
  tab.x.push_back(100.0 * gmax);
  tab.y.push_back((*law)(gmax));
  tab.line_width = 2.0;
  tab.color = plot::Color{0.0f, 0.447f, 0.698f};

  plot::Series lin;
  lin.label = "linear law \\tau = \\gamma/S_1, S_1 = " + fmt_markup(d.s1, 4) + " psi^{\\minus1}";
  lin.x = {0.0, 100.0 * gmax};
  lin.y = {0.0, gmax / d.s1};
  lin.line = plot::LineStyle::Dashed;
  lin.line_width = 1.8;
  lin.color = plot::Color{0.835f, 0.369f, 0.0f};

  plot::Figure fig;
  apply_size(fig, Kind::Stress, o);
  fig.title = "Shear stress-strain laws (Celi 1992, Fig. 3)";
  plot::Axes ax;
  ax.xlabel = "Engineering shear strain \\gamma (%)";
  ax.ylabel = "Shear stress \\tau (psi)";
  ax.legend = plot::Axes::Legend::UpperLeft;
  ax.xlim = std::make_pair(0.0, 100.0 * gmax);
  ax.series = {lin, tab};
  ax.ref_lines.push_back({plot::RefLine::Horizontal, 0.0, plot::LineStyle::None});
  fig.panels.push_back(std::move(ax));
  apply_axes_override(fig, o.axes);
  // Stresses from zero: keep the automatic top, drop the margin below zero.
  if (!o.axes.ymin && !o.axes.ymax) {
    const plot::PanelGeometry g = plot::layout(fig).front();
    fig.panels.front().ylim = std::make_pair(0.0, g.y1);
  }
  return fig;
}

}  // namespace imra::figures
