// Tests of structure/warping.hpp.
#include "structure/warping.hpp"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace imra::structure {
namespace {

static_assert(WarpingFunction<BilinearWarping, double>);
static_assert(WarpingFunction<BilinearWarping, ceres::Jet<double, 2>>);
static_assert(WarpingFunction<NoWarping, double>);

// Saint-Venant free warping of a thin-walled single-cell box, by marching
// d psi/ds = q/(G t theta') - r_n around the wall mid-line (CCW seen from +x),
// with the Bredt constant q/(G theta') = 2A / (contour integral of ds/t), and
// psi normalised to zero mean (contour integral of psi t ds = 0).  Returns
// psi at the contour points.  A numerical route independent of the algebra in
// structure-warping.md.
struct ContourPoint {
  double y, z, psi;
};

std::vector<ContourPoint> march_box_warping(double c, double h, double t1, double t2, int n_per_wall) {
  struct Wall {
    double y0, z0, y1, z1, t;
  };
  const double Y = 0.5 * c, Z = 0.5 * h;
  const std::vector<Wall> walls{{Y, 0, Y, Z, t2},  {Y, Z, -Y, Z, t1},  {-Y, Z, -Y, -Z, t2},
                                {-Y, -Z, Y, -Z, t1}, {Y, -Z, Y, 0, t2}};
  double ds_over_t = 0.0;
  for (const Wall& w : walls) ds_over_t += std::hypot(w.y1 - w.y0, w.z1 - w.z0) / w.t;
  const double K = 2.0 * c * h / ds_over_t;
  std::vector<ContourPoint> pts;
  std::vector<double> weights;  // t ds of each point (for the mean)
  double psi = 0.0;
  for (const Wall& w : walls) {
    const double len = std::hypot(w.y1 - w.y0, w.z1 - w.z0);
    const double ty = (w.y1 - w.y0) / len, tz = (w.z1 - w.z0) / len;
    const double ds = len / n_per_wall;
    for (int k = 0; k < n_per_wall; ++k) {
      const double s_mid = (k + 0.5) * ds;
      const double y = w.y0 + ty * s_mid, z = w.z0 + tz * s_mid;
      const double r_n = y * tz - z * ty;
      const double slope = K / w.t - r_n;
      pts.push_back({y, z, psi + 0.5 * ds * slope});
      weights.push_back(w.t * ds);
      psi += ds * slope;
    }
  }
  EXPECT_NEAR(psi, 0.0, 1e-12 * c * h);  // single-valued around the cell
  double mean = 0.0, wsum = 0.0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    mean += pts[i].psi * weights[i];
    wsum += weights[i];
  }
  for (ContourPoint& p : pts) p.psi -= mean / wsum;
  return pts;
}

TEST(Warping, BetaVanishesWhenWallStiffnessesBalance) {
  // c t2 = h t1
  EXPECT_EQ(thin_walled_box_warping_beta(0.2, 0.05, 0.004, 0.001), 0.0);
  EXPECT_EQ(thin_walled_box_warping_beta(1.0, 1.0, 0.01, 0.01), 0.0);  // square, equal walls
  const BoxDimensions box{0.2 + 0.001, 0.05 + 0.004, 0.004, 0.001};   // outer dims, same mid-line
  EXPECT_NEAR(thin_walled_box_warping_beta(box), 0.0, 1e-15);
}

TEST(Warping, BetaMatchesMarchedSaintVenantWarping) {
  for (auto [c, h, t1, t2] : {std::array{0.2, 0.05, 0.004, 0.006}, std::array{0.1, 0.08, 0.002, 0.009},
                              std::array{0.3, 0.03, 0.003, 0.001}}) {
    const BilinearWarping w{thin_walled_box_warping_beta(c, h, t1, t2)};
    double scale = 0.0;
    for (const ContourPoint& p : march_box_warping(c, h, t1, t2, 200)) {
      EXPECT_NEAR(w.value(p.y, p.z), p.psi, 1e-12 * c * h) << "at (" << p.y << ", " << p.z << ")";
      scale = std::max(scale, std::abs(p.psi));
    }
    EXPECT_GT(scale, 1e-3 * c * h);  // a non-trivial warping field was compared
  }
}

// Sign checks from the derivation: shear-flow continuity at a corner,
// t1 (1 - beta) h = t2 (1 + beta) c, i.e. the top-wall and side-wall shear
// strains gamma_xs = theta' (d phi~/ds + r_n) carry the same q = G t gamma.
TEST(Warping, ShearFlowIsContinuousAndLimitsHaveTheDerivedSigns) {
  const double c = 0.15, h = 0.04, t1 = 0.003, t2 = 0.005;
  const BilinearWarping w = BilinearWarping{thin_walled_box_warping_beta(c, h, t1, t2)};
  // Top wall (z = h/2, CCW tangent -e_y): gamma_xs = -(phi~_y - z) = z - beta z.
  const double gamma_top = -(w.d_dy(0.01, 0.5 * h) - 0.5 * h);
  // LE wall (y = c/2, tangent +e_z): gamma_xs = phi~_z + y.
  const double gamma_le = w.d_dz(0.5 * c, 0.01) + 0.5 * c;
  EXPECT_GT(gamma_top, 0.0);
  EXPECT_GT(gamma_le, 0.0);
  EXPECT_NEAR(t1 * gamma_top, t2 * gamma_le, 1e-15);
  // Bredt: q/(G theta') = 2A / contour integral of ds/t.
  EXPECT_NEAR(t1 * gamma_top, 2.0 * c * h / (2.0 * c / t1 + 2.0 * h / t2), 1e-15);
  // Vanishing vertical walls: the flat flanges warp like an open section about
  // the axis, beta -> +1; vanishing horizontal walls: beta -> -1.
  EXPECT_NEAR(thin_walled_box_warping_beta(c, h, t1, 1e-12), 1.0, 1e-8);
  EXPECT_NEAR(thin_walled_box_warping_beta(c, h, 1e-12, t2), -1.0, 1e-8);
  // A wide, shallow box with equal walls: beta < 0 (the printed sign would give > 0).
  EXPECT_LT(thin_walled_box_warping_beta(0.2, 0.05, 0.004, 0.004), 0.0);
  // Swapping the roles of y and z (a quarter turn) changes the sign.
  EXPECT_NEAR(thin_walled_box_warping_beta(c, h, t1, t2), -thin_walled_box_warping_beta(h, c, t2, t1), 1e-15);
}

// Ritz route: minimising the torsion energy of phi~ = beta y0 z0 over the
// actual patch section, with the flange-law shear bookkeeping (horizontal
// flanges carry tau_xy only, vertical flanges tau_xz only), gives
// beta = (Izz_xy - Iyy_xz)/(Izz_xy + Iyy_xz); it tends to the thin-walled
// formula as t/c -> 0 and reproduces Bredt's torsion constant.
TEST(Warping, RitzMinimiserOnPatchSectionsConvergesToTheFormula) {
  const double c_mid = 0.2, h_mid = 0.05;
  double previous_error = 1.0;
  for (double scale : {0.04, 0.02, 0.01, 0.005}) {
    const double t1 = scale * 0.1 * c_mid, t2 = scale * 0.15 * c_mid;
    const BoxDimensions box{c_mid + t2, h_mid + t1, t1, t2};
    BoxMaterials roles{0, 0, 1, 1, 1, 1};  // 0: horizontal flanges, 1: vertical flanges
    const CrossSection s = thin_walled_box(box, roles);
    const double Izz_xy = moment(s, 0, 0, 2), Iyy_xz = moment(s, 1, 2, 0);
    const double beta = thin_walled_box_warping_beta(box);
    const double err = std::abs(ritz_bilinear_warping_beta(Izz_xy, Iyy_xz) - beta);
    EXPECT_LT(err, 0.6 * previous_error);  // O(t/c)
    previous_error = err;
    const double J = bilinear_warping_torsion_constant(Izz_xy, Iyy_xz, beta);
    const double J_bredt = 4.0 * c_mid * c_mid * h_mid * h_mid / (2.0 * c_mid / t1 + 2.0 * h_mid / t2);
    EXPECT_NEAR(J / J_bredt, 1.0, 0.2 * scale);
    // The printed (opposite) sign is far from the energy minimum.
    EXPECT_GT(bilinear_warping_torsion_constant(Izz_xy, Iyy_xz, -beta), 1.3 * J);
  }
  EXPECT_LT(previous_error, 1e-3);
}

TEST(Warping, RitzIsExactForTheEllipse) {
  // Ellipse with semi-axes a (y0), b (z0): phi~ = -(a^2 - b^2)/(a^2 + b^2) y0 z0.
  const double a = 0.3, b = 0.1;
  EXPECT_NEAR(ritz_bilinear_warping_beta(ellipse(a, b, 2000, 0)), -(a * a - b * b) / (a * a + b * b), 1e-5);
}

TEST(Warping, InterfaceWorksWithJets) {
  using Jet = ceres::Jet<double, 2>;
  const BilinearWarping w{0.37};
  const Jet y(0.2, 0), z(-0.1, 1);
  const Jet v = w.value(y, z);
  EXPECT_DOUBLE_EQ(v.a, 0.37 * 0.2 * -0.1);
  EXPECT_DOUBLE_EQ(v.v[0], w.d_dy(0.2, -0.1));
  EXPECT_DOUBLE_EQ(v.v[1], w.d_dz(0.2, -0.1));
  ASSERT_EQ(w.polynomial_terms().size(), 1u);
  EXPECT_EQ(w.polynomial_terms()[0].p, 1);
  EXPECT_EQ(w.polynomial_terms()[0].q, 1);
  EXPECT_EQ(NoWarping{}.value(y, z).a, 0.0);
  EXPECT_THROW(thin_walled_box_warping_beta(0.1, 0.0, 0.01, 0.01), std::invalid_argument);
}

}  // namespace
}  // namespace imra::structure
