// Sections of the fully implicit path: calibration to the station stiffness,
// composite coupling, tabulated shear law, warping.
#include "structure/section_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "deck/shear_table.hpp"
#include "fem/assembly.hpp"
#include "structure/blade_structural_operator.hpp"
#include "structure/section_resultants.hpp"
#include "structure/warping.hpp"

namespace imra::structure {

namespace {
const StationStiffness kBaseline{0.009963734922, 0.02990433356, 0.002292111211};

LaminaProperties t300() { return t300_5208(); }

BoxSpec box(double ply_deg, bool warping = false) {
  BoxSpec b;
  b.width = 0.5 * 0.055;
  b.t1 = 0.02 * 0.055;
  b.t2 = 0.02 * 0.055;
  b.lamina = t300();
  b.ply_angle = ply_deg * std::numbers::pi / 180;
  b.warping = warping;
  return b;
}

// Linearised section stiffness by differentiating the resultants at zero strain.
std::array<std::array<double, 3>, 3> tangent(const SectionModel& s) {
  using J = ceres::Jet<double, 3>;
  GeneralizedStrains<J> g{J(0.0, 0), J(0.0, 1), J(0.0, 2), J(0.0)};
  const auto S = section_resultants(s, g, GeometricPitch{});
  std::array<std::array<double, 3>, 3> K{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) K[i][j] = S[i].v[j];
  return K;
}
}  // namespace

TEST(SectionModel, EquivalentSectionsReproduceTheStationStiffness) {
  for (const SectionModel& s : {equivalent_rectangle(kBaseline, 0.0275), equivalent_ellipse(kBaseline, 0.0275),
                                composite_box(kBaseline, box(0.0)).section}) {
    const auto K = tangent(s);
    EXPECT_NEAR(K[0][0], kBaseline.ei_lag, 1e-12 * kBaseline.ei_lag);   // lag
    EXPECT_NEAR(K[1][1], kBaseline.ei_flap, 1e-12 * kBaseline.ei_flap); // flap
    EXPECT_NEAR(K[2][2], kBaseline.gj, 1e-12 * kBaseline.gj);          // torsion
    EXPECT_NEAR(K[0][2], 0.0, 1e-14);
    EXPECT_NEAR(K[1][2], 0.0, 1e-14);
  }
}

// Composite box at Lambda = 0: the blade's linearised fully implicit operator is
// the isotropic baseline's stiffness.
TEST(SectionModel, CompositeBoxAtZeroPlyAngleIsTheBaseline) {
  model::RotorModel r;
  model::SectionProperties p;
  p.ei_flap = kBaseline.ei_flap, p.ei_lag = kBaseline.ei_lag, p.gj = kBaseline.gj, p.km2 = 0.025, p.chord = 0.055;
  r.blade = model::BladeProperties({{0.0, p}, {1.0, p}});
  model::StructuralOptions o;
  o.section.shape = model::SectionChoice::Shape::Box;
  o.section.composite = true;
  const LaminaProperties L = t300();
  o.section.e1 = L.E1, o.section.e2 = L.E2, o.section.g12 = L.G12, o.section.nu12 = L.nu12;
  const BladeStructuralOperator op(r, 8, o, 0.0);
  const fem::BladeMatrices bm = fem::assemble_blade(r, 8, 0.0);
  const Eigen::MatrixXd K0 = bm.elastic + bm.tension;
  const Eigen::MatrixXd K = op.jacobian(Eigen::VectorXd::Zero(op.size()));
  EXPECT_LT((K - K0).norm() / K0.norm(), 1e-12);
}

// Lambda != 0 couples lag bending and torsion through Qbar16 of the inner side
// walls: d(lag moment)/d(twist) = -int Qbar16 y0^2 over them (the side walls sit
// at y0 = +-c/2), so the coupling has the sign of -Qbar16(Lambda), odd in Lambda;
// flap-torsion coupling stays zero by symmetry.
TEST(SectionModel, PlyAngleGivesLagTorsionCouplingOfTheClassicalSign) {
  for (double deg : {-30.0, 30.0}) {
    const CalibratedBox b = composite_box(kBaseline, box(deg));
    const auto K = tangent(b.section);
    const auto Qb = transformed_reduced_stiffness(reduced_stiffness(t300()), deg * std::numbers::pi / 180);
    EXPECT_NE(K[0][2], 0.0);
    EXPECT_EQ(std::signbit(K[0][2]), !std::signbit(Qb.Q16)) << deg;
    EXPECT_NEAR(K[1][2], 0.0, 1e-12 * std::abs(K[0][2]));
    EXPECT_NEAR(K[0][2], K[2][0], 1e-12 * std::abs(K[0][2]));  // symmetric tangent
    EXPECT_NEAR(b.section.stiffness().ei_lag_torsion, K[0][2], 1e-12 * std::abs(K[0][2]));
  }
  EXPECT_NEAR(tangent(composite_box(kBaseline, box(30)).section)[0][2],
              -tangent(composite_box(kBaseline, box(-30)).section)[0][2], 1e-10);
}

// A table of the linear law (S2 = 0) reproduces the linear law exactly, at the
// table points and between them; the S2 != 0 table softens the torsion.
TEST(SectionModel, TabulatedShearLaw) {
  std::vector<std::pair<double, double>> linear;
  for (int i = 0; i <= 50; ++i) linear.emplace_back(0.0004 * i, 0.0004 * i / 0.125e-5);
  const SectionModel a = equivalent_rectangle(kBaseline, 0.0275);
  const SectionModel b = equivalent_rectangle(kBaseline, 0.0275, {linear});
  ASSERT_FALSE(b.all_linear());
  for (double tau : {0.0, 0.01, 0.05, 0.2}) {
    GeneralizedStrains<double> g{0.01, -0.02, tau, 0.0};
    const auto Sa = section_resultants(a, g, GeometricPitch{});
    const auto Sb = section_resultants(b, g, GeometricPitch{});
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(Sb[j], Sa[j], 1e-12 * (std::abs(Sa[j]) + 1e-12)) << tau << " " << j;
  }
  deck::Diagnostics diag;
  const auto table = deck::read_shear_table_file(std::string(IMRA_SOURCE_DIR) + "/decks/shear_law_table.dat", diag);
  ASSERT_FALSE(diag.has_errors());
  const SectionModel c = equivalent_rectangle(kBaseline, 0.0275, {table.points});
  GeneralizedStrains<double> big{0.0, 0.0, 0.5, 0.0};  // large twist: shear strains up to ~0.009
  const double linear_torque = section_resultants(a, big, GeometricPitch{})[2];
  const double table_torque = section_resultants(c, big, GeometricPitch{})[2];
  EXPECT_LT(table_torque, linear_torque);
  EXPECT_GT(table_torque, 0.5 * linear_torque);
}

// Warping: beta = 0 is exactly no warping; with phi~ = beta y0 z0 the St-Venant
// torsion stiffness of a solid rectangle becomes G (1 - beta)^2 Izz + (1 + beta)^2 Iyy
// (the bilinear Ritz energy), and beta = the Ritz optimum lowers GJ.
TEST(SectionModel, Warping) {
  const double b = 0.03, h = 0.01, G = 1.0;
  const CrossSection geo = solid_rectangle(b, h, 0);
  const SectionModel none(geo, {{0, IsotropicLinearLaw{1.0, G}}}, 0.0);
  const double Iyy = b * b * b * h / 12, Izz = b * h * h * h / 12;
  for (double beta : {0.0, 0.4, ritz_bilinear_warping_beta(Izz, Iyy)}) {
    const SectionModel w(geo, {{0, IsotropicLinearLaw{1.0, G}}}, beta);
    const double gj = tangent(w)[2][2];
    EXPECT_NEAR(gj, G * ((1 - beta) * (1 - beta) * Izz + (1 + beta) * (1 + beta) * Iyy), 1e-12 * gj) << beta;
    EXPECT_NEAR(gj, bilinear_warping_torsion_constant(Izz, Iyy, beta) * G, 1e-12 * gj) << beta;
  }
  EXPECT_LT(tangent(SectionModel(geo, {{0, IsotropicLinearLaw{1.0, G}}}, ritz_bilinear_warping_beta(Izz, Iyy)))[2][2],
            tangent(none)[2][2]);
}

// The tabulated law on the other isotropic shapes: a table of the linear law reproduces the linear
// law exactly on the ellipse (collapsed Gauss on the polygon's triangles, exact for the degree-4
// integrands) and on the isotropic box (Gauss on its rectangles), at small and large strains; the
// calibration (the tangent at zero strain) is the station's; the paper's table softens the torsion.
TEST(SectionModel, TabulatedShearLawOnEveryIsotropicShape) {
  std::vector<std::pair<double, double>> linear;
  for (int i = 1; i <= 50; ++i) linear.emplace_back(0.0004 * i, 0.0004 * i / 0.125e-5);
  deck::Diagnostics diag;
  const auto paper = deck::read_shear_table_file(std::string(IMRA_SOURCE_DIR) + "/decks/shear_law_table.dat", diag);
  ASSERT_FALSE(diag.has_errors());
  BoxSpec iso = box(0.0);
  iso.isotropic = true;
  auto iso_with = [&](std::optional<ShearTable> t) {
    BoxSpec b = iso;
    b.shear_table = std::move(t);
    return composite_box(kBaseline, b).section;
  };
  struct Shape {
    const char* name;
    SectionModel linear_law, linear_table, paper_table;
  };
  const Shape shapes[] = {
      {"ellipse", equivalent_ellipse(kBaseline, 0.0275), equivalent_ellipse(kBaseline, 0.0275, {linear}),
       equivalent_ellipse(kBaseline, 0.0275, {paper.points})},
      {"isotropic box", iso_with({}), iso_with(linear), iso_with(paper.points)}};
  for (const Shape& sh : shapes) {
    ASSERT_FALSE(sh.linear_table.all_linear()) << sh.name;
    const auto K = tangent(sh.paper_table);
    EXPECT_NEAR(K[0][0], kBaseline.ei_lag, 1e-12 * kBaseline.ei_lag) << sh.name;
    EXPECT_NEAR(K[1][1], kBaseline.ei_flap, 1e-12 * kBaseline.ei_flap) << sh.name;
    EXPECT_NEAR(K[2][2], kBaseline.gj, 1e-12 * kBaseline.gj) << sh.name;
    for (double tau : {0.0, 0.01, 0.05, 0.2}) {
      GeneralizedStrains<double> g{0.01, -0.02, tau, 0.0};
      const auto Sa = section_resultants(sh.linear_law, g, GeometricPitch{});
      const auto Sb = section_resultants(sh.linear_table, g, GeometricPitch{});
      for (int j = 0; j < 3; ++j)
        EXPECT_NEAR(Sb[j], Sa[j], 1e-12 * (std::abs(Sa[j]) + 1e-12)) << sh.name << " " << tau << " " << j;
    }
    GeneralizedStrains<double> big{0.0, 0.0, 0.5, 0.0};
    const double linear_torque = section_resultants(sh.linear_law, big, GeometricPitch{})[2];
    const double table_torque = section_resultants(sh.paper_table, big, GeometricPitch{})[2];
    EXPECT_LT(table_torque, linear_torque) << sh.name;
    EXPECT_GT(table_torque, 0.5 * linear_torque) << sh.name;
  }
  // The composite box's laminae keep their linear law.
  BoxSpec comp = box(30.0);
  comp.shear_table = linear;
  EXPECT_THROW(composite_box(kBaseline, comp), std::invalid_argument);
}

// A given warping constant: the box uses it instead of Eq. 63; on the ellipse the Ritz beta
// (Izz - Iyy) / (Izz + Iyy) is the exact Saint-Venant warping, and the calibrated section's
// torsion stiffness drops from GJ to GJ 4 Izz Iyy / (Izz + Iyy)^2 -- for the true ellipse
// G pi a^3 b^3 / (a^2 + b^2), i.e. GJ 4 a^2 b^2 / (a^2 + b^2)^2 (Timoshenko and Goodier, Sec. 105).
TEST(SectionModel, GivenWarpingConstant) {
  BoxSpec b = box(0.0, true);
  const CalibratedBox formula = composite_box(kBaseline, b);
  EXPECT_NEAR(formula.section.warping_beta(), thin_walled_box_warping_beta(formula.dimensions), 1e-15);
  b.beta = 0.125;
  EXPECT_EQ(composite_box(kBaseline, b).section.warping_beta(), 0.125);
  b.warping = false;
  EXPECT_EQ(composite_box(kBaseline, b).section.warping_beta(), 0.0);  // BETA without WARPING does nothing

  const double width = 0.0275, a = 0.5 * width, bz = a * std::sqrt(kBaseline.ei_flap / kBaseline.ei_lag);
  const SectionModel plain = equivalent_ellipse(kBaseline, width);
  const double Iyy = moment(plain.geometry(), 2, 0), Izz = moment(plain.geometry(), 0, 2);
  const double beta = ritz_bilinear_warping_beta(Izz, Iyy);
  EXPECT_NEAR(beta, (bz * bz - a * a) / (a * a + bz * bz), 1e-3);
  const SectionModel warped = equivalent_ellipse(kBaseline, width, {std::nullopt, beta});
  const double gj = tangent(warped)[2][2];
  EXPECT_NEAR(gj, kBaseline.gj * 4 * Izz * Iyy / ((Izz + Iyy) * (Izz + Iyy)), 1e-12 * gj);
  const double exact = 4 * a * a * bz * bz / ((a * a + bz * bz) * (a * a + bz * bz));
  EXPECT_NEAR(gj / kBaseline.gj, exact, 2e-3 * exact);  // the 64-gon's moments
  EXPECT_LT(gj, kBaseline.gj);
  // The same on the rectangle: the bilinear Ritz energy with the calibrated G.
  const SectionModel rect = equivalent_rectangle(kBaseline, width, {std::nullopt, 0.3});
  const double br = width, hr = width * std::sqrt(kBaseline.ei_flap / kBaseline.ei_lag);
  const double Iy = br * br * br * hr / 12, Iz = br * hr * hr * hr / 12;
  EXPECT_NEAR(tangent(rect)[2][2], kBaseline.gj * bilinear_warping_torsion_constant(Iz, Iy, 0.3) / (Iy + Iz),
              1e-12 * kBaseline.gj);
  // A tabulated law with warping on the ellipse: the collapsed rule is no longer exact (degree-8
  // integrands) but close.
  std::vector<std::pair<double, double>> linear;
  for (int i = 1; i <= 50; ++i) linear.emplace_back(0.0004 * i, 0.0004 * i / 0.125e-5);
  const SectionModel warped_table = equivalent_ellipse(kBaseline, width, {linear, beta});
  GeneralizedStrains<double> g{0.01, -0.02, 0.2, 0.05};
  const auto Sa = section_resultants(warped, g, GeometricPitch{});
  const auto Sb = section_resultants(warped_table, g, GeometricPitch{});
  for (int j = 0; j < 4; ++j) EXPECT_NEAR(Sb[j], Sa[j], 1e-6 * (std::abs(Sa[j]) + 1e-9)) << j;
}

}  // namespace imra::structure
