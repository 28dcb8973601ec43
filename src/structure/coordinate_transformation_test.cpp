// Tests of structure/coordinate_transformation.hpp: [S] and [S],x.
#include "structure/coordinate_transformation.hpp"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <random>

#include "structure/test_fields.hpp"

namespace imra::structure {
namespace {

using test::SmoothField;

double max_abs(const Matrix3<double>& m) { return m.cwiseAbs().maxCoeff(); }

AxisKinematics<double> random_kinematics(std::mt19937& rng) {
  std::uniform_real_distribution<double> slope(-1.0, 1.0), axial(-0.5, 1.0), angle(-std::numbers::pi, std::numbers::pi),
      rate(-3.0, 3.0);
  AxisKinematics<double> k;
  k.u_x = axial(rng);
  k.v_x = slope(rng);
  k.w_x = slope(rng);
  k.phi = angle(rng);
  k.u_xx = rate(rng);
  k.v_xx = rate(rng);
  k.w_xx = rate(rng);
  k.phi_x = rate(rng);
  return k;
}

TEST(CoordinateTransformation, UndeformedIsIdentity) {
  const AxisKinematics<double> k{};
  EXPECT_LT(max_abs(coordinate_transformation(k) - Matrix3<double>::Identity()), 1e-16);
  EXPECT_LT(max_abs(coordinate_transformation_x(k)), 1e-16);
}

TEST(CoordinateTransformation, OrthonormalRightHandedAndTangentRowForLargeRandomDeflections) {
  std::mt19937 rng(20240611u);
  for (int n = 0; n < 1000; ++n) {
    const AxisKinematics<double> k = random_kinematics(rng);
    const Matrix3<double> S = coordinate_transformation(k);
    EXPECT_LT(max_abs(S * S.transpose() - Matrix3<double>::Identity()), 1e-13) << "sample " << n;
    EXPECT_NEAR(S.determinant(), 1.0, 1e-13) << "sample " << n;
    const Eigen::Vector3d tangent(1.0 + k.u_x, k.v_x, k.w_x);
    EXPECT_LT((S.row(0).transpose() - tangent / tangent.norm()).cwiseAbs().maxCoeff(), 1e-15) << "sample " << n;
  }
}

// Single-rotation cases written down by hand.
TEST(CoordinateTransformation, ElementaryRotations) {
  {  // pure lag slope: rotation about e_z, e'_y tilts back toward -x
    AxisKinematics<double> k;
    k.v_x = 0.75;  // c = 0.8, s = 0.6
    Matrix3<double> expected;
    expected << 0.8, 0.6, 0.0, -0.6, 0.8, 0.0, 0.0, 0.0, 1.0;
    EXPECT_LT(max_abs(coordinate_transformation(k) - expected), 1e-15);
  }
  {  // pure flap slope: e'_x = (1, 0, w')/L, e'_z = (-w', 0, 1)/L
    AxisKinematics<double> k;
    k.w_x = 0.75;
    Matrix3<double> expected;
    expected << 0.8, 0.0, 0.6, 0.0, 1.0, 0.0, -0.6, 0.0, 0.8;
    EXPECT_LT(max_abs(coordinate_transformation(k) - expected), 1e-15);
  }
  {  // pure torsion, nose up: e'_y = (0, cos, sin), e'_z = (0, -sin, cos)
    AxisKinematics<double> k;
    k.phi = 0.3;
    Matrix3<double> expected;
    expected << 1, 0, 0, 0, std::cos(0.3), std::sin(0.3), 0, -std::sin(0.3), std::cos(0.3);
    EXPECT_LT(max_abs(coordinate_transformation(k) - expected), 1e-16);
  }
  {  // axial stretch alone does not rotate
    AxisKinematics<double> k;
    k.u_x = 0.4;
    EXPECT_LT(max_abs(coordinate_transformation(k) - Matrix3<double>::Identity()), 1e-16);
  }
}

TEST(CoordinateTransformation, GeometricPitchIsAFurtherRotationAboutTheDeformedAxis) {
  std::mt19937 rng(7u);
  for (int n = 0; n < 50; ++n) {
    const AxisKinematics<double> k = random_kinematics(rng);
    const double theta_G = 0.2 + 0.01 * n, theta_G_x = -0.15;
    Matrix3<double> Rx;
    Rx << 1, 0, 0, 0, std::cos(theta_G), std::sin(theta_G), 0, -std::sin(theta_G), std::cos(theta_G);
    const AxisKinematics<double> kp = with_geometric_pitch(k, theta_G, theta_G_x);
    EXPECT_LT(max_abs(coordinate_transformation(kp) - Rx * coordinate_transformation(k)), 1e-14);
    EXPECT_DOUBLE_EQ(kp.phi_x, k.phi_x + theta_G_x);
  }
}

// [S],x against central differences of [S] along a smooth, large displacement
// field; the error must fall like h^2.
TEST(CoordinateTransformation, RateMatchesCentralDifferencesWithSecondOrderConvergence) {
  const SmoothField field(0.8);
  for (double x : {0.05, 0.31, 0.62, 0.97}) {
    const Matrix3<double> exact = coordinate_transformation_x(field.kinematics(x));
    double err[2];
    const double hs[2] = {2e-3, 1e-3};
    for (int i = 0; i < 2; ++i) {
      const double h = hs[i];
      const Matrix3<double> fd = (coordinate_transformation(field.kinematics(x + h)) -
                                  coordinate_transformation(field.kinematics(x - h))) /
                                 (2.0 * h);
      err[i] = max_abs(fd - exact);
    }
    EXPECT_LT(err[1], 1e-5) << "x = " << x;  // ~ h^2 S'''/6 with O(1) slopes
    EXPECT_NEAR(err[0] / err[1], 4.0, 0.2) << "x = " << x;
  }
}

// Independent route: e'_i,x = k x e'_i, i.e. [S],x = Omega [S] with the
// body rates of the Euler sequence.
TEST(CoordinateTransformation, RateEqualsAngularRateTimesTriad) {
  std::mt19937 rng(99u);
  for (int n = 0; n < 200; ++n) {
    const AxisKinematics<double> k = random_kinematics(rng);
    const EulerAngleTerms<double> e = euler_angle_terms(k);
    const double kx = e.rate_x - e.rate_z * e.sy;
    const double ky = e.rate_y * e.cx + e.rate_z * e.cy * e.sx;
    const double kz = -e.rate_y * e.sx + e.rate_z * e.cy * e.cx;
    Matrix3<double> Omega;
    Omega << 0, kz, -ky, -kz, 0, kx, ky, -kx, 0;
    const Matrix3<double> S = coordinate_transformation(k);
    EXPECT_LT(max_abs(coordinate_transformation_x(k) - Omega * S), 1e-13) << "sample " << n;
    // S S_x^T is antisymmetric (derivative of S S^T = I).
    const Matrix3<double> A = S * coordinate_transformation_x(k).transpose();
    EXPECT_LT(max_abs(A + A.transpose()), 1e-13);
  }
}

TEST(CoordinateTransformation, JetDerivativeWithRespectToLagSlopeEqualsCentralDifference) {
  using Jet = ceres::Jet<double, 1>;
  std::mt19937 rng(5u);
  for (int n = 0; n < 20; ++n) {
    const AxisKinematics<double> k = random_kinematics(rng);
    AxisKinematics<Jet> kj;
    kj.u_x = Jet(k.u_x);
    kj.v_x = Jet(k.v_x, 0);
    kj.w_x = Jet(k.w_x);
    kj.phi = Jet(k.phi);
    const Matrix3<Jet> Sj = coordinate_transformation(kj);
    const double h = 1e-5;
    AxisKinematics<double> kp = k, km = k;
    kp.v_x += h;
    km.v_x -= h;
    const Matrix3<double> fd = (coordinate_transformation(kp) - coordinate_transformation(km)) / (2.0 * h);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        EXPECT_NEAR(Sj(i, j).v[0], fd(i, j), 1e-8) << "S" << i + 1 << j + 1;
        EXPECT_NEAR(Sj(i, j).a, coordinate_transformation(k)(i, j), 1e-15);
      }
    }
  }
}

// d([S],x)/d(v'') = d[S]/d(v'): [S],x is linear in the second derivatives.
TEST(CoordinateTransformation, JetRateIsLinearInCurvatureArguments) {
  using Jet = ceres::Jet<double, 2>;
  std::mt19937 rng(11u);
  for (int n = 0; n < 20; ++n) {
    const AxisKinematics<double> k = random_kinematics(rng);
    AxisKinematics<Jet> kj;
    kj.u_x = Jet(k.u_x);
    kj.u_xx = Jet(k.u_xx);
    kj.v_x = Jet(k.v_x, 0);
    kj.v_xx = Jet(k.v_xx, 1);
    kj.w_x = Jet(k.w_x);
    kj.w_xx = Jet(k.w_xx);
    kj.phi = Jet(k.phi);
    kj.phi_x = Jet(k.phi_x);
    const Matrix3<Jet> S = coordinate_transformation(kj);
    const Matrix3<Jet> Sx = coordinate_transformation_x(kj);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(Sx(i, j).v[1], S(i, j).v[0], 1e-14);
    }
  }
}

}  // namespace
}  // namespace imra::structure
