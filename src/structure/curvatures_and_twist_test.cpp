// Tests of structure/curvatures_and_twist.hpp.
#include "structure/curvatures_and_twist.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "structure/test_fields.hpp"

namespace imra::structure {
namespace {

using test::SmoothField;

TEST(CurvaturesAndTwist, Eq14EqualsEulerRateFormulas) {
  std::mt19937 rng(3u);
  std::uniform_real_distribution<double> s(-1.0, 1.0), r(-3.0, 3.0);
  for (int n = 0; n < 500; ++n) {
    AxisKinematics<double> k{0.5 * s(rng), r(rng), s(rng), r(rng), s(rng), r(rng), 3.0 * s(rng), r(rng)};
    const CurvaturesAndTwist<double> a = curvatures_and_twist(k);
    const CurvaturesAndTwist<double> b = curvatures_and_twist_from_euler_rates(euler_angle_terms(k));
    EXPECT_NEAR(a.kappa_y, b.kappa_y, 1e-13);
    EXPECT_NEAR(a.kappa_z, b.kappa_z, 1e-13);
    EXPECT_NEAR(a.tau, b.tau, 1e-13);
    // The equivalent forms e'_y . e'_x,x and -e'_y . e'_z,x.
    const TransformationAndRate<double> t = coordinate_transformation_with_rate(k);
    EXPECT_NEAR(a.kappa_y, t.S.row(1).dot(t.S_x.row(0)), 1e-13);
    EXPECT_NEAR(a.kappa_z, t.S.row(2).dot(t.S_x.row(0)), 1e-13);
    EXPECT_NEAR(a.tau, -t.S.row(1).dot(t.S_x.row(2)), 1e-13);
  }
}

// kappa and tau from central differences of the triad along a large deflection field.
TEST(CurvaturesAndTwist, MatchFiniteDifferencesOfTheTriad) {
  const SmoothField field(0.9);
  for (double x : {0.1, 0.45, 0.8}) {
    const Matrix3<double> S = coordinate_transformation(field.kinematics(x));
    const CurvaturesAndTwist<double> exact = curvatures_and_twist(field.kinematics(x));
    double err[2];
    const double hs[2] = {2e-3, 1e-3};
    for (int i = 0; i < 2; ++i) {
      const double h = hs[i];
      const Matrix3<double> D = (coordinate_transformation(field.kinematics(x + h)) -
                                 coordinate_transformation(field.kinematics(x - h))) /
                                (2.0 * h);
      const double ky = -S.row(0).dot(D.row(1));
      const double kz = -S.row(0).dot(D.row(2));
      const double tw = S.row(2).dot(D.row(1));
      err[i] = std::max({std::abs(ky - exact.kappa_y), std::abs(kz - exact.kappa_z), std::abs(tw - exact.tau)});
    }
    EXPECT_LT(err[1], 1e-5) << "x = " << x;  // ~ h^2 S'''/6 with O(1) slopes
    EXPECT_NEAR(err[0] / err[1], 4.0, 0.25) << "x = " << x;
  }
}

// Exact cases: an inextensible axis bent into a circle of radius rho in the
// lag plane, in the flap plane; pure torsion.
TEST(CurvaturesAndTwist, ExactCircleAndPureTorsion) {
  const double rho = 0.7;
  for (double x : {0.0, 0.3, 0.9}) {
    const double c = std::cos(x / rho), s = std::sin(x / rho);
    AxisKinematics<double> lag;  // (x + u, v) = rho (sin(x/rho), 1 - cos(x/rho))
    lag.u_x = c - 1.0;
    lag.u_xx = -s / rho;
    lag.v_x = s;
    lag.v_xx = c / rho;
    const CurvaturesAndTwist<double> a = curvatures_and_twist(lag);
    EXPECT_NEAR(a.kappa_y, 1.0 / rho, 1e-14);
    EXPECT_NEAR(a.kappa_z, 0.0, 1e-14);
    EXPECT_NEAR(a.tau, 0.0, 1e-14);

    AxisKinematics<double> flap;  // (x + u, w) = rho (sin, 1 - cos)
    flap.u_x = c - 1.0;
    flap.u_xx = -s / rho;
    flap.w_x = s;
    flap.w_xx = c / rho;
    const CurvaturesAndTwist<double> b = curvatures_and_twist(flap);
    EXPECT_NEAR(b.kappa_y, 0.0, 1e-14);
    EXPECT_NEAR(b.kappa_z, 1.0 / rho, 1e-14);
    EXPECT_NEAR(b.tau, 0.0, 1e-14);
  }
  AxisKinematics<double> torsion;
  torsion.phi = 1.2;
  torsion.phi_x = 0.37;
  const CurvaturesAndTwist<double> t = curvatures_and_twist(torsion);
  EXPECT_NEAR(t.tau, 0.37, 1e-15);
  EXPECT_NEAR(t.kappa_y, 0.0, 1e-15);
  EXPECT_NEAR(t.kappa_z, 0.0, 1e-15);
}

// Small-deflection limits.  With amplitude A (u = O(A^2), v, w, phi = O(A)),
// max over stations of |remainder| is measured at A and A/2; the ratio
// gives the order: 2^n for O(A^n).
struct Remainders {
  double ky1, ky2, kz1, kz2, t1, t2, t4;
};

Remainders remainders(double A) {
  const SmoothField f(A);
  Remainders r{};
  for (int i = 0; i <= 20; ++i) {
    const double x = 0.05 * i;
    const CurvaturesAndTwist<double> c = curvatures_and_twist(f.kinematics(x));
    r.ky1 = std::max(r.ky1, std::abs(c.kappa_y - f.v_xx(x)));
    r.ky2 = std::max(r.ky2, std::abs(c.kappa_y - f.v_xx(x) - f.phi(x) * f.w_xx(x)));
    r.kz1 = std::max(r.kz1, std::abs(c.kappa_z - f.w_xx(x)));
    r.kz2 = std::max(r.kz2, std::abs(c.kappa_z - f.w_xx(x) + f.phi(x) * f.v_xx(x)));
    r.t1 = std::max(r.t1, std::abs(c.tau - f.phi_x(x)));
    r.t2 = std::max(r.t2, std::abs(c.tau - f.phi_x(x) - f.v_xx(x) * f.w_x(x)));
  }
  return r;
}

TEST(CurvaturesAndTwist, SmallDeflectionLimits) {
  const double A = 0.02;
  const Remainders a = remainders(A), b = remainders(0.5 * A);
  // kappa_y -> v'', kappa_z -> w'' with an O(eps^2) remainder ...
  EXPECT_NEAR(a.ky1 / b.ky1, 4.0, 0.2);
  EXPECT_NEAR(a.kz1 / b.kz1, 4.0, 0.2);
  // ... which is phi w'' and -phi v'': then the remainder is O(eps^3).
  EXPECT_NEAR(a.ky2 / b.ky2, 8.0, 0.4);
  EXPECT_NEAR(a.kz2 / b.kz2, 8.0, 0.4);
  // tau - phi' = O(eps^2) (the v''w' term); tau - phi' - v''w' = O(eps^4).
  EXPECT_NEAR(a.t1 / b.t1, 4.0, 0.2);
  EXPECT_NEAR(a.t2 / b.t2, 16.0, 0.8);
  // And the remainders are small relative to the leading terms.
  EXPECT_LT(a.ky1, 0.05 * A);
  EXPECT_LT(a.t2, 20.0 * A * A * A * A);
}

}  // namespace
}  // namespace imra::structure
