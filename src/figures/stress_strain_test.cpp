// Stress-strain figure: the committed SHEARTB table and the linear law.
#include "figures/stress_strain.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "figures/test_support.hpp"
#include "deck/shear_table.hpp"
#include "structure/stress_strain_law.hpp"

namespace imra::figures {
namespace {

ShearLawData committed_table() {
  deck::Diagnostics diag;
  ShearLawData d;
  d.table = deck::read_shear_table_file(std::string(IMRA_SOURCE_DIR) + "/decks/shear_law_table.dat", diag).points;
  EXPECT_FALSE(diag.has_errors());
  d.table_name = "shear_law_table.dat";
  return d;
}

TEST(StressStrain, LinearAndTabulatedLaws) {
  ShearLawData d = committed_table();
  ASSERT_EQ(d.table.size(), 101u);
  d.gamma_max = 0.01;
  const plot::Figure f = stress_strain(d);
  ASSERT_EQ(f.panels.size(), 1u);
  const auto& s = f.panels[0].series;
  ASSERT_EQ(s.size(), 2u);
  const plot::Series& lin = s[0];
  const plot::Series& tab = s[1];
  // Linear: tau = gamma / S1 = 0.01 / 1.25e-6 = 8000 psi at 1 % strain (x in percent).
  EXPECT_EQ(lin.line, plot::LineStyle::Dashed);
  EXPECT_DOUBLE_EQ(lin.x.back(), 1.0);
  EXPECT_NEAR(lin.y.back(), 8000.0, 1e-9);
  EXPECT_NE(lin.label.find("1.25\\times10^{\\minus6}"), std::string::npos) << lin.label;
  // Tabulated: the table nodes up to 1 % (0, 0.0002, ..., 0.01: 51 points), values from the table.
  ASSERT_EQ(tab.x.size(), 51u);
  EXPECT_NEAR(tab.x[5], 0.1, 1e-15);
  EXPECT_NEAR(tab.y[5], 793.8759413680779, 1e-9);
  EXPECT_NEAR(tab.y.back(), 5715.1, 0.1);  // doc/theory/structure-shear-law.md
  EXPECT_NE(tab.label.find("101 SHEARTB points"), std::string::npos);
  EXPECT_EQ(f.panels[0].xlabel, "Engineering shear strain \\gamma (%)");
  EXPECT_EQ(f.panels[0].ylabel, "Shear stress \\tau (psi)");
  ASSERT_TRUE(f.panels[0].ylim);
  EXPECT_EQ(f.panels[0].ylim->first, 0.0);
  EXPECT_GE(f.panels[0].ylim->second, 8000.0);
}

TEST(StressStrain, GammaMaxBetweenNodesEndsOnTheLaw) {
  ShearLawData d = committed_table();
  d.gamma_max = 0.0011;
  const plot::Series tab = stress_strain(d).panels[0].series[1];
  EXPECT_NEAR(tab.x.back(), 0.11, 1e-15);
  const structure::TabulatedShearLaw law(d.table);
  EXPECT_DOUBLE_EQ(tab.y.back(), law(0.0011));
}

TEST(StressStrain, InvalidTableIsAnError) {
  ShearLawData d;
  d.table = {{0.001, 100.0}, {0.0005, 200.0}};  // strains not increasing
  d.table_name = "bad.dat";
  try {
    stress_strain(d);
    FAIL();
  } catch (const FigureError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.dat"), std::string::npos);
  }
  d.table.clear();
  EXPECT_THROW(stress_strain(d), FigureError);
}

}  // namespace
}  // namespace imra::figures
