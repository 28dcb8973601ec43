// Tests of structure/stress_strain_law.hpp.
#include "structure/stress_strain_law.hpp"

#include "deck/shear_table.hpp"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

namespace imra::structure {
namespace {

constexpr double kS1 = 0.125e-5;  // 1/psi, Celi 1992 Eq. 54
constexpr double kS2 = 1.53e-14;  // 1/psi^3

static_assert(StressStrainLawFor<IsotropicLinearLaw, double>);
static_assert(StressStrainLawFor<HorizontalFlangeLaw, ceres::Jet<double, 3>>);
static_assert(StressStrainLawFor<TabulatedShearMaterialLaw, ceres::Jet<double, 2>>);

// Exact inverse of gamma = S1 tau + S2 tau^3 by Newton's method, written
// independently of the table tool.  Starting at gamma/S1 (>= the root for
// gamma > 0) the iterates decrease monotonically to the root (f convex).
double newton_inverse(double gamma, double s1, double s2) {
  if (gamma < 0.0) return -newton_inverse(-gamma, s1, s2);
  double tau = gamma / s1;
  for (int it = 0; it < 200; ++it) {
    const double f = s1 * tau + s2 * tau * tau * tau - gamma;
    const double step = f / (s1 + 3.0 * s2 * tau * tau);
    tau -= step;
    if (std::abs(step) <= 1e-16 * std::abs(tau)) break;
  }
  return tau;
}

struct ShearTableFile {
  std::vector<std::pair<double, double>> cards;
  double reported_max_relative_error = -1.0;
  int reported_points = -1;
};

ShearTableFile read_committed_table() {
  std::ifstream in(IMRA_STRUCTURE_SHEAR_TABLE);
  if (!in) throw std::runtime_error(std::string("cannot open ") + IMRA_STRUCTURE_SHEAR_TABLE);
  std::stringstream buffer;
  buffer << in.rdbuf();
  ShearTableFile f;
  deck::Diagnostics diag;
  f.cards = deck::read_shear_table_file(IMRA_STRUCTURE_SHEAR_TABLE, diag).points;
  if (diag.has_errors()) throw std::runtime_error(std::string("errors in ") + IMRA_STRUCTURE_SHEAR_TABLE);
  std::istringstream lines(buffer.str());
  std::string line;
  const std::string rel_key = "$ max relative interpolation error:";
  const std::string n_key = "$ number of points:";
  while (std::getline(lines, line)) {
    if (line.rfind(rel_key, 0) == 0) f.reported_max_relative_error = std::stod(line.substr(rel_key.size()));
    if (line.rfind(n_key, 0) == 0) f.reported_points = std::stoi(line.substr(n_key.size()));
  }
  return f;
}

TEST(StressStrainLaw, IsotropicLinearUsesEngineeringShearStrain) {
  const IsotropicLinearLaw law{70e9, 26e9};
  const SectionStrain<double> e = from_tensor_strains(1e-3, 2e-4, -3e-4);
  EXPECT_DOUBLE_EQ(e.gamma_xy, 4e-4);
  EXPECT_DOUBLE_EQ(e.gamma_xz, -6e-4);
  const SectionStress<double> s = law(e);
  EXPECT_DOUBLE_EQ(s.sigma_xx, 70e9 * 1e-3);
  EXPECT_DOUBLE_EQ(s.tau_xy, 26e9 * 4e-4);  // tau = G gamma = 2 G eps_xy
  EXPECT_DOUBLE_EQ(s.tau_xz, 26e9 * -6e-4);
}

TEST(StressStrainLaw, FlangeLawsCoupleTheRightShearStrain) {
  const LaminaProperties p = t300_5208();
  const double L = 30.0 * std::numbers::pi / 180.0;
  const auto B = transformed_reduced_stiffness(reduced_stiffness(p), L);
  const SectionStrain<double> e{1e-3, 2e-3, -5e-4};
  const SectionStress<double> h = horizontal_flange_law(p, L)(e);
  EXPECT_DOUBLE_EQ(h.sigma_xx, B.Q11 * 1e-3 + B.Q16 * 2e-3);
  EXPECT_DOUBLE_EQ(h.tau_xy, B.Q16 * 1e-3 + B.Q66 * 2e-3);
  EXPECT_EQ(h.tau_xz, 0.0);
  const SectionStress<double> v = vertical_flange_law(p, L)(e);
  EXPECT_DOUBLE_EQ(v.sigma_xx, B.Q11 * 1e-3 + B.Q16 * -5e-4);
  EXPECT_EQ(v.tau_xy, 0.0);
  EXPECT_DOUBLE_EQ(v.tau_xz, B.Q16 * 1e-3 + B.Q66 * -5e-4);
  // At zero ply angle a flange is uncoupled.
  const SectionStress<double> z = vertical_flange_law(p, 0.0)(e);
  EXPECT_NEAR(z.sigma_xx, reduced_stiffness(p).Q11 * 1e-3, 1e-6);
}

TEST(StressStrainLaw, VariantDispatchIsTheDirectCallForJets) {
  using Jet = ceres::Jet<double, 3>;
  const std::vector<StressStrainLaw> laws{IsotropicLinearLaw{2.0, 0.7},
                                          vertical_flange_law(t300_5208(), 0.4),
                                          horizontal_flange_law(t300_5208(), -0.4)};
  const SectionStrain<Jet> e{Jet(1e-3, 0), Jet(-2e-3, 1), Jet(4e-4, 2)};
  for (const StressStrainLaw& law : laws) {
    const SectionStress<Jet> a = evaluate(law, e);
    const SectionStress<Jet> b = std::visit([&](const auto& l) { return l(e); }, law);
    EXPECT_EQ(a.sigma_xx.a, b.sigma_xx.a);
    EXPECT_EQ(a.tau_xz.v[2], b.tau_xz.v[2]);
  }
  // Linear laws: the Jet derivatives are the stiffness coefficients.
  const SectionStress<Jet> s = evaluate(laws[1], e);
  const auto A = std::get<VerticalFlangeLaw>(laws[1]).A;
  EXPECT_DOUBLE_EQ(s.sigma_xx.v[0], A.A11);
  EXPECT_DOUBLE_EQ(s.sigma_xx.v[2], A.A16);
  EXPECT_DOUBLE_EQ(s.tau_xz.v[2], A.A66);
  EXPECT_EQ(s.sigma_xx.v[1], 0.0);
}

// S2 = 0: the table of gamma_i / S1 reproduces tau = gamma / S1 at and between
// the nodes (the strain nodes of the committed file), for negative strains
// (odd extension) and past the end (linear extrapolation).
TEST(TabulatedShearLaw, LinearTableReproducesLinearLawToRoundOff) {
  const ShearTableFile f = read_committed_table();
  std::vector<double> g, t;
  for (const auto& [strain, stress] : f.cards) {
    g.push_back(strain);
    t.push_back(strain / kS1);
  }
  const TabulatedShearLaw law(g, t);
  for (double x : g) EXPECT_NEAR(law(x), x / kS1, 1e-14 * std::abs(x / kS1)) << x;
  std::mt19937 rng(17u);
  std::uniform_real_distribution<double> d(-1.5 * g.back(), 1.5 * g.back());
  for (int i = 0; i < 2000; ++i) {
    const double x = d(rng);
    EXPECT_NEAR(law(x), x / kS1, 1e-13 * std::abs(x / kS1) + 1e-12) << x;
  }
}

TEST(TabulatedShearLaw, CommittedNonlinearTableIsWithinItsReportedBound) {
  const ShearTableFile f = read_committed_table();
  ASSERT_GT(f.reported_max_relative_error, 0.0);
  EXPECT_LT(f.reported_max_relative_error, 1e-3);  // < 0.1 % of tau
  EXPECT_EQ(static_cast<int>(f.cards.size()), f.reported_points);
  ASSERT_GE(f.cards.back().first, 0.01);  // covers shear strains up to 1 %
  // Every node is on the cubic.
  for (const auto& [g, t] : f.cards) {
    EXPECT_NEAR(t, newton_inverse(g, kS1, kS2), 1e-12 * std::abs(t) + 1e-12) << g;
  }
  const TabulatedShearLaw law(f.cards);
  double worst = 0.0;
  for (std::size_t i = 0; i + 1 < f.cards.size(); ++i) {
    const double g0 = f.cards[i].first, g1 = f.cards[i + 1].first;
    for (int k = 1; k < 200; ++k) {
      const double g = g0 + (g1 - g0) * k / 200.0;
      const double exact = newton_inverse(g, kS1, kS2);
      worst = std::max(worst, std::abs(law(g) - exact) / exact);
      EXPECT_NEAR(law(-g), -law(g), 1e-12 * exact);
    }
  }
  EXPECT_LE(worst, f.reported_max_relative_error);
  EXPECT_GT(worst, 0.5 * f.reported_max_relative_error);  // the bound is not vacuous
  // The law is genuinely nonlinear: at gamma = 0.01 tau is well below gamma/S1.
  EXPECT_NEAR(law(0.01) / (0.01 / kS1), newton_inverse(0.01, kS1, kS2) / (0.01 / kS1), 1e-3);
  EXPECT_LT(law(0.01), 0.75 * 0.01 / kS1);
}

TEST(TabulatedShearLaw, JetDerivativeIsTheSegmentSlope) {
  using Jet = ceres::Jet<double, 1>;
  const ShearTableFile f = read_committed_table();
  const TabulatedShearLaw law(f.cards);
  const auto& c = f.cards;
  std::mt19937 rng(23u);
  std::uniform_int_distribution<std::size_t> seg(0, c.size() - 2);
  std::uniform_real_distribution<double> frac(0.01, 0.99);
  for (int n = 0; n < 500; ++n) {
    const std::size_t i = seg(rng);
    const double slope = (c[i + 1].second - c[i].second) / (c[i + 1].first - c[i].first);
    const double g = c[i].first + frac(rng) * (c[i + 1].first - c[i].first);
    for (double sign : {1.0, -1.0}) {
      const Jet tau = law(Jet(sign * g, 0));
      EXPECT_NEAR(tau.v[0], slope, 1e-9 * slope);
      EXPECT_DOUBLE_EQ(tau.a, law(sign * g));
      EXPECT_DOUBLE_EQ(law.slope(sign * g), tau.v[0]);
    }
  }
  // Past the end: the last segment's slope, and the value continues linearly.
  const std::size_t last = c.size() - 1;
  const double end_slope = (c[last].second - c[last - 1].second) / (c[last].first - c[last - 1].first);
  const Jet beyond = law(Jet(2.0 * c[last].first, 0));
  EXPECT_NEAR(beyond.v[0], end_slope, 1e-9 * end_slope);
  EXPECT_NEAR(beyond.a, c[last].second + end_slope * c[last].first, 1e-9 * beyond.a);
  // Through the material law with Jets.
  const TabulatedShearMaterialLaw mat{1.0e7, law};
  const SectionStress<Jet> s = mat(SectionStrain<Jet>{Jet(1e-3), Jet(0.5 * (c[3].first + c[4].first), 0), Jet(0.0)});
  EXPECT_NEAR(s.tau_xy.v[0], (c[4].second - c[3].second) / (c[4].first - c[3].first), 1e-6);
  EXPECT_EQ(s.sigma_xx.v[0], 0.0);
}

TEST(TabulatedShearLaw, ImplicitOriginScaleAndValidation) {
  const TabulatedShearLaw law({0.01, 0.02}, {10.0, 15.0}, 2.0);  // origin prepended, stresses doubled
  EXPECT_DOUBLE_EQ(law(0.005), 10.0);
  EXPECT_DOUBLE_EQ(law(-0.015), -25.0);
  EXPECT_DOUBLE_EQ(law(0.03), 40.0);
  EXPECT_THROW(TabulatedShearLaw({0.0, 0.01}, {1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(TabulatedShearLaw({0.02, 0.01}, {1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(TabulatedShearLaw({-0.01, 0.01}, {1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(TabulatedShearLaw(std::vector<double>{}, std::vector<double>{}), std::invalid_argument);
}

}  // namespace
}  // namespace imra::structure
