#pragma once
// Shear stress-strain curves (Celi 1992 Fig. 3): the linear law tau = gamma / S1
// and the tabulated nonlinear law of a SHEARTB table (Hahn & Tsai), shear
// stress in psi against engineering shear strain in percent.
#include <string>
#include <utility>
#include <vector>

#include "figures/figure_common.hpp"
#include "plot/figure.hpp"

namespace imra::figures {

struct ShearLawData {
  std::vector<std::pair<double, double>> table;  // (gamma, tau psi) pairs of the SHEARTB cards
  double s1 = 1.25e-6;                           // 1/psi
  double gamma_max = 0;                          // largest strain shown; 0 = end of the table
  std::string table_name;                        // for the legend, e.g. "shear_law_table.dat"
};

// Throws FigureError on an invalid table (structure::TabulatedShearLaw's checks) or S1 <= 0.
plot::Figure stress_strain(const ShearLawData& d, const FigureOptions& o = {});

}  // namespace imra::figures
