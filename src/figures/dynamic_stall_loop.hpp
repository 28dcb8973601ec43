#pragma once
// The dynamic-stall loop of a pitching airfoil (STALL figure): normal force and quarter-chord
// moment against the angle of attack over one cycle of alpha = mean + amplitude sin(k s), from the
// Leishman-Beddoes model (aero/dynamic_stall.hpp) driven by a C81 table at one Mach number, with
// the table's static curves beside it (doc/theory/unsteady-airfoil.md).
#include <string>

#include "aero/airfoil_table.hpp"
#include "aero/dynamic_stall.hpp"
#include "figures/figure_common.hpp"
#include "plot/figure.hpp"

namespace imra::figures {

struct StallLoopData {
  aero::AirfoilTable table;
  std::string table_name;  // for the legend
  double mach = 0.3;
  double mean_deg = 10.0, amplitude_deg = 10.0, k = 0.1;
  // cn_alpha is replaced by the table's slope at alpha = 0, cm0 and K0..K2 by the centre-of-pressure
  // law fitted to the table's static moment over the plotted angles (aero::fit_centre_of_pressure).
  aero::DynamicStallParameters parameters;
};

// The table's static normal force cl cos alpha + cd sin alpha at the data's Mach number.
aero::StaticNormalForce static_normal_force(const aero::AirfoilTable& table, double mach);

// Throws FigureError when the loop is not finite (a table the model cannot use).
plot::Figure dynamic_stall_loop(const StallLoopData& d, const FigureOptions& o = {});

}  // namespace imra::figures
