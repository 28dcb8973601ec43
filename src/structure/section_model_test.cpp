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
  const SectionModel b = equivalent_rectangle(kBaseline, 0.0275, linear);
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
  const SectionModel c = equivalent_rectangle(kBaseline, 0.0275, table.points);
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

}  // namespace imra::structure
