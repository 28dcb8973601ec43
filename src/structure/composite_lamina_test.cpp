// Tests of structure/composite_lamina.hpp (classical lamination theory).
#include "structure/composite_lamina.hpp"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace imra::structure {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kGPa = 1.0e9;

ReducedStiffness<double> t300() { return reduced_stiffness(t300_5208()); }

TEST(CompositeLamina, ReducedStiffnessOfT300_5208) {
  const ReducedStiffness<double> Q = t300();
  // Hand values (doc/theory/structure-composite-lamina.md): nu21 = 0.0159337,
  // 1 - nu12 nu21 = 0.995539.
  EXPECT_NEAR(Q.Q11 / kGPa, 181.811, 1e-3);
  EXPECT_NEAR(Q.Q12 / kGPa, 2.8969, 1e-4);
  EXPECT_NEAR(Q.Q22 / kGPa, 10.3462, 1e-4);
  EXPECT_NEAR(Q.Q66 / kGPa, 7.17, 1e-12);
  // Compliance check: [Q] is the inverse of the plane-stress compliance.
  const LaminaProperties p = t300_5208();
  Eigen::Matrix3d S;
  S << 1 / p.E1, -p.nu12 / p.E1, 0, -p.nu12 / p.E1, 1 / p.E2, 0, 0, 0, 1 / p.G12;
  Eigen::Matrix3d Qm;
  Qm << Q.Q11, Q.Q12, 0, Q.Q12, Q.Q22, 0, 0, 0, Q.Q66;
  EXPECT_LT((Qm * S - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(CompositeLamina, ZeroAndNinetyDegrees) {
  const ReducedStiffness<double> Q = t300();
  const auto B0 = transformed_reduced_stiffness(Q, 0.0);
  EXPECT_DOUBLE_EQ(B0.Q11, Q.Q11);
  EXPECT_DOUBLE_EQ(B0.Q12, Q.Q12);
  EXPECT_DOUBLE_EQ(B0.Q22, Q.Q22);
  EXPECT_DOUBLE_EQ(B0.Q66, Q.Q66);
  EXPECT_EQ(B0.Q16, 0.0);
  EXPECT_EQ(B0.Q26, 0.0);
  const auto B90 = transformed_reduced_stiffness(Q, 90.0 * kDeg);
  EXPECT_NEAR(B90.Q11, Q.Q22, 1e-12 * Q.Q11);
  EXPECT_NEAR(B90.Q22, Q.Q11, 1e-12 * Q.Q11);
  EXPECT_NEAR(B90.Q12, Q.Q12, 1e-12 * Q.Q11);
  EXPECT_NEAR(B90.Q66, Q.Q66, 1e-12 * Q.Q11);
  EXPECT_NEAR(B90.Q16, 0.0, 1e-12 * Q.Q11);
  EXPECT_NEAR(B90.Q26, 0.0, 1e-12 * Q.Q11);
}

TEST(CompositeLamina, CouplingTermsAreOddInThePlyAngle) {
  const ReducedStiffness<double> Q = t300();
  for (double deg : {5.0, 15.0, 30.0, 45.0, 60.0, 80.0}) {
    const auto P = transformed_reduced_stiffness(Q, deg * kDeg);
    const auto M = transformed_reduced_stiffness(Q, -deg * kDeg);
    EXPECT_NEAR(P.Q16, -M.Q16, 1e-12 * Q.Q11);
    EXPECT_NEAR(P.Q26, -M.Q26, 1e-12 * Q.Q11);
    EXPECT_NEAR(P.Q11, M.Q11, 1e-12 * Q.Q11);
    EXPECT_NEAR(P.Q66, M.Q66, 1e-12 * Q.Q11);
    EXPECT_GT(P.Q16, 0.0);  // fibres toward +s stiffen sigma_x against +gamma_xs
  }
}

TEST(CompositeLamina, TsaiPaganoInvariants) {
  const ReducedStiffness<double> Q = t300();
  const LaminaInvariants U = tsai_pagano_invariants(Q);
  // Values for T300/5208 (doc): U1..U5 = 76.368, 85.732, 19.710, 22.607, 26.880 GPa.
  EXPECT_NEAR(U.U1 / kGPa, 76.368, 1e-3);
  EXPECT_NEAR(U.U2 / kGPa, 85.732, 1e-3);
  EXPECT_NEAR(U.U3 / kGPa, 19.710, 1e-3);
  EXPECT_NEAR(U.U4 / kGPa, 22.607, 1e-3);
  EXPECT_NEAR(U.U5 / kGPa, 26.880, 1e-3);
  for (double deg = -90.0; deg <= 90.0; deg += 7.5) {
    const double L = deg * kDeg;
    const auto B = transformed_reduced_stiffness(Q, L);
    // Multiple-angle form agrees with the power form.
    const auto C = transformed_from_invariants(U, L);
    EXPECT_NEAR(B.Q11, C.Q11, 1e-12 * Q.Q11);
    EXPECT_NEAR(B.Q12, C.Q12, 1e-12 * Q.Q11);
    EXPECT_NEAR(B.Q16, C.Q16, 1e-12 * Q.Q11);
    EXPECT_NEAR(B.Q22, C.Q22, 1e-12 * Q.Q11);
    EXPECT_NEAR(B.Q26, C.Q26, 1e-12 * Q.Q11);
    EXPECT_NEAR(B.Q66, C.Q66, 1e-12 * Q.Q11);
    // Angle-independent combinations of Qbar equal U1, U4, U5.
    EXPECT_NEAR((3 * B.Q11 + 3 * B.Q22 + 2 * B.Q12 + 4 * B.Q66) / 8.0, U.U1, 1e-12 * Q.Q11);
    EXPECT_NEAR((B.Q11 + B.Q22 + 6 * B.Q12 - 4 * B.Q66) / 8.0, U.U4, 1e-12 * Q.Q11);
    EXPECT_NEAR((B.Q11 + B.Q22 - 2 * B.Q12 + 4 * B.Q66) / 8.0, U.U5, 1e-12 * Q.Q11);
    EXPECT_NEAR(B.Q66 - B.Q12, Q.Q66 - Q.Q12, 1e-12 * Q.Q11);
  }
}

// Independent route: Qbar = T^-1 Q R T R^-1 (stress and strain rotations).
TEST(CompositeLamina, AgreesWithMatrixRotation) {
  const ReducedStiffness<double> Q = t300();
  Eigen::Matrix3d Qm;
  Qm << Q.Q11, Q.Q12, 0, Q.Q12, Q.Q22, 0, 0, 0, Q.Q66;
  const Eigen::Matrix3d R = Eigen::Vector3d(1, 1, 2).asDiagonal();  // engineering <-> tensor shear
  for (double deg : {-70.0, -30.0, 10.0, 30.0, 55.0}) {
    const double m = std::cos(deg * kDeg), n = std::sin(deg * kDeg);
    Eigen::Matrix3d T;  // {sigma_1, sigma_2, tau_12} = T {sigma_x, sigma_s, tau_xs}
    T << m * m, n * n, 2 * m * n, n * n, m * m, -2 * m * n, -m * n, m * n, m * m - n * n;
    const Eigen::Matrix3d Qbar = T.inverse() * Qm * R * T * R.inverse();
    const auto B = transformed_reduced_stiffness(Q, deg * kDeg);
    EXPECT_NEAR(B.Q11, Qbar(0, 0), 1e-12 * Q.Q11);
    EXPECT_NEAR(B.Q12, Qbar(0, 1), 1e-12 * Q.Q11);
    EXPECT_NEAR(B.Q16, Qbar(0, 2), 1e-12 * Q.Q11);
    EXPECT_NEAR(B.Q22, Qbar(1, 1), 1e-12 * Q.Q11);
    EXPECT_NEAR(B.Q26, Qbar(1, 2), 1e-12 * Q.Q11);
    EXPECT_NEAR(B.Q66, Qbar(2, 2), 1e-12 * Q.Q11);
  }
}

TEST(CompositeLamina, T300At30DegreesAgainstHandValues) {
  const auto B = transformed_reduced_stiffness(t300(), 30.0 * kDeg);
  // Hand values in doc/theory/structure-composite-lamina.md (GPa).
  EXPECT_NEAR(B.Q11 / kGPa, 109.379, 2e-3);
  EXPECT_NEAR(B.Q12 / kGPa, 32.463, 2e-3);
  EXPECT_NEAR(B.Q22 / kGPa, 23.647, 2e-3);
  EXPECT_NEAR(B.Q16 / kGPa, 54.193, 2e-3);
  EXPECT_NEAR(B.Q26 / kGPa, 20.054, 2e-3);
  EXPECT_NEAR(B.Q66 / kGPa, 36.736, 2e-3);
}

TEST(CompositeLamina, JetDerivativeWithRespectToPlyAngle) {
  using Jet = ceres::Jet<double, 1>;
  const ReducedStiffness<double> Q = t300();
  const LaminaInvariants U = tsai_pagano_invariants(Q);
  for (double deg : {-40.0, 0.0, 20.0, 30.0}) {
    const double L = deg * kDeg;
    const auto B = transformed_reduced_stiffness(Q, Jet(L, 0));
    // d/dL of the multiple-angle form.
    EXPECT_NEAR(B.Q11.v[0], -2 * U.U2 * std::sin(2 * L) - 4 * U.U3 * std::sin(4 * L), 1e-12 * Q.Q11);
    EXPECT_NEAR(B.Q16.v[0], U.U2 * std::cos(2 * L) + 4 * U.U3 * std::cos(4 * L), 1e-12 * Q.Q11);
    EXPECT_NEAR(B.Q66.v[0], 4 * U.U3 * std::sin(4 * L), 1e-12 * Q.Q11);
  }
}

TEST(CompositeLamina, FlangeStiffnessReductions) {
  const LaminaProperties p = t300_5208();
  const ReducedStiffness<double> Q = t300();
  // Paper (eps_ss = 0): Qbar11, Qbar16, Qbar66.
  const auto B = transformed_reduced_stiffness(Q, 30.0 * kDeg);
  const auto A = flange_stiffness(B);
  EXPECT_EQ(A.A11, B.Q11);
  EXPECT_EQ(A.A16, B.Q16);
  EXPECT_EQ(A.A66, B.Q66);
  // sigma_ss = 0 at 0 and 90 degrees gives back the engineering moduli.
  const auto A0 = flange_stiffness(transformed_reduced_stiffness(Q, 0.0), FlangeAssumption::zero_transverse_stress);
  EXPECT_NEAR(A0.A11, p.E1, 1e-12 * p.E1);
  EXPECT_NEAR(A0.A66, p.G12, 1e-12 * p.E1);
  EXPECT_EQ(A0.A16, 0.0);
  const auto A90 =
      flange_stiffness(transformed_reduced_stiffness(Q, 90.0 * kDeg), FlangeAssumption::zero_transverse_stress);
  EXPECT_NEAR(A90.A11, p.E2, 1e-9 * p.E1);
}

TEST(CompositeLamina, RejectsNonPhysicalProperties) {
  EXPECT_THROW(reduced_stiffness({-1.0, 1.0, 1.0, 0.3}), std::invalid_argument);
  EXPECT_THROW(reduced_stiffness({1.0, 1.0, 1.0, 1.5}), std::invalid_argument);
}

}  // namespace
}  // namespace imra::structure
