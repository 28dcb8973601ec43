// The trim variables and equations (solve/trim.hpp, doc/theory/trim.md) against
// closed forms written out here: the flight state each kind makes of its variables,
// and residuals that vanish exactly at loads built to satisfy the equilibrium
// (force in wind axes (-D, 0, W), zero moments about the c.g., Glauert's inflow).
#include "solve/trim.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "aero/inflow.hpp"
#include "model/uniform_rotor.hpp"

namespace imra::solve {
namespace {

// The baseline blade on a coarse mesh: the trim problem uses only its lift slope and solidity.
struct SmallBlade {
  model::RotorModel rotor = model::baseline_rotor();
  fem::ModalSolution modes;
  std::vector<int> basis;
  SmallBlade() {
    rotor.air_density = 1.0;
    modes = fem::rotating_modes(rotor, 4, 0.0);
    model::ModeSelection sel;
    sel.n_lag = 1, sel.n_flap = 1, sel.n_torsion = 0;
    basis = fem::select_modal_basis(modes, sel);
  }
  BladeEquations equations() const {
    model::StructuralOptions so;
    so.path = model::StructuralPath::Explicit;
    so.jacobian = model::JacobianMethod::Analytic;
    return BladeEquations(rotor, modes, basis, 4, so, {});
  }
};

// Shaft axes in wind axes, C = R_y(alpha) R_x(phi) (doc/theory/trim.md), written out.
Eigen::Matrix3d shaft_in_wind(double a, double f) {
  Eigen::Matrix3d Ry, Rx;
  Ry << std::cos(a), 0, -std::sin(a), 0, 1, 0, std::sin(a), 0, std::cos(a);
  Rx << 1, 0, 0, 0, std::cos(f), -std::sin(f), 0, std::sin(f), std::cos(f);
  return Ry * Rx;
}

// The thrust that Glauert's momentum equation gives for lambda_i at (mu_x, mu_y, lambda_free).
double glauert_thrust(double li, double mux, double muy, double lf) {
  return 2.0 * li * std::sqrt(mux * mux + muy * muy + (lf + li) * (lf + li));
}

TEST(TrimProblem, PropulsiveFlightStateFromTheShaftTilt) {
  const SmallBlade b;
  const BladeEquations eq = b.equations();
  model::TrimSpec ts;
  ts.weight_coefficient = 0.006;
  ts.flat_plate = 0.01;
  const double mu = 0.3;
  const TrimProblem tp(eq, ts, mu);
  ASSERT_EQ(tp.size(), 6);
  EXPECT_EQ(tp.variable_names()[3], "alpha_s");
  Eigen::VectorXd t(6);
  t << 0.15, 0.02, -0.05, 0.08, -0.03, 0.011;
  const FlightState f = tp.flight_state(t);
  EXPECT_DOUBLE_EQ(f.controls.theta0, 0.15);
  EXPECT_DOUBLE_EQ(f.controls.theta1c, 0.02);
  EXPECT_DOUBLE_EQ(f.controls.theta1s, -0.05);
  // The free stream (mu, 0, 0) of the wind axes in shaft axes: (mu cos a, -mu sin a sin f, -mu sin a cos f);
  // lambda_free is its component down through the disk.
  EXPECT_NEAR(f.stream.mu_x, mu * std::cos(0.08), 1e-15);
  EXPECT_NEAR(f.stream.mu_y, -mu * std::sin(0.08) * std::sin(-0.03), 1e-15);
  EXPECT_NEAR(f.stream.inflow.lambda_free, mu * std::sin(0.08) * std::cos(-0.03), 1e-15);
  EXPECT_DOUBLE_EQ(f.stream.inflow.lambda_induced, 0.011);
  EXPECT_DOUBLE_EQ(f.stream.inflow.kx, 0.0);  // uniform inflow
  EXPECT_EQ(tp.shaft_angles(t), Eigen::Vector2d(0.08, -0.03));
}

TEST(TrimProblem, PropulsiveResidualsVanishAtTheEquilibriumLoads) {
  const SmallBlade b;
  const BladeEquations eq = b.equations();
  model::TrimSpec ts;
  ts.weight_coefficient = 0.006;
  ts.flat_plate = 0.012;
  ts.x_cg = 0.02;
  ts.h_cg = 0.25;
  const double mu = 0.25, a = 0.06, ph = 0.01, li = 0.009;
  const TrimProblem tp(eq, ts, mu);
  Eigen::VectorXd t(6);
  t << 0.14, 0.01, -0.04, a, ph, li;
  const FlightState f = tp.flight_state(t);
  // Loads built from the equilibrium: wind-axis force (-D, 0, W) in shaft axes ...
  const double drag = 0.5 * mu * mu * ts.flat_plate;
  RotorLoads L;
  L.force = shaft_in_wind(a, ph).transpose() * Eigen::Vector3d(-drag, 0.0, ts.weight_coefficient);
  // ... and the hub moment that cancels the force's moment about the c.g.
  const Eigen::Vector3d arm(-ts.x_cg, 0.0, ts.h_cg);
  L.moment = -arm.cross(L.force);
  // The thrust must also be Glauert's for the given inflow: choose lambda_i to match it.
  const double ct = L.force[2];
  double lam_i = li;
  for (int k = 0; k < 100; ++k)  // fixed point of lambda_i = C_T / (2 sqrt(mux^2 + muy^2 + lambda^2))
    lam_i = ct / (2.0 * std::sqrt(f.stream.mu_x * f.stream.mu_x + f.stream.mu_y * f.stream.mu_y +
                                  std::pow(f.stream.inflow.lambda_free + lam_i, 2)));
  t[5] = lam_i;
  ASSERT_NEAR(glauert_thrust(lam_i, f.stream.mu_x, f.stream.mu_y, f.stream.inflow.lambda_free), ct, 1e-15);
  const Eigen::VectorXd r = tp.residuals(t, L, Eigen::Vector2d::Zero());
  ASSERT_EQ(r.size(), 6);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(r[i], 0.0, 1e-12) << tp.residual_names()[i];
  // A vertical force excess dF in wind axes shows as dF / C_W in the vertical residual alone
  // (the inflow residual also sees the thrust change).
  const double dF = 1e-4;
  RotorLoads L2 = L;
  L2.force += shaft_in_wind(a, ph).transpose() * Eigen::Vector3d(0.0, 0.0, dF);
  L2.moment = -arm.cross(L2.force);
  const Eigen::VectorXd r2 = tp.residuals(t, L2, Eigen::Vector2d::Zero());
  EXPECT_NEAR(r2[0], 0.0, 1e-12);
  EXPECT_NEAR(r2[1], 0.0, 1e-12);
  EXPECT_NEAR(r2[2], dF / ts.weight_coefficient, 1e-12);
  EXPECT_NEAR(r2[3], 0.0, 1e-12);
  EXPECT_NEAR(r2[4], 0.0, 1e-12);
  const double lref = std::sqrt(ts.weight_coefficient / 2.0);
  const double lam = f.stream.inflow.lambda_free + lam_i;
  const double mux = f.stream.mu_x, muy = f.stream.mu_y;
  EXPECT_NEAR(r2[5], (lam_i - L2.force[2] / (2.0 * std::sqrt(mux * mux + muy * muy + lam * lam))) / lref, 1e-12);
}

TEST(TrimProblem, WindTunnelTargetsThrustAndFlappingOrMoments) {
  const SmallBlade b;
  const BladeEquations eq = b.equations();
  model::TrimSpec ts;
  ts.kind = model::TrimKind::WindTunnel;
  ts.weight_coefficient = 0.007;
  ts.shaft_angle = -0.04;
  const double mu = 0.35;
  const TrimProblem flap(eq, ts, mu);
  ASSERT_EQ(flap.size(), 4);
  EXPECT_TRUE(flap.uses_flapping());
  Eigen::VectorXd t(4);
  t << 0.12, 0.01, -0.06, 0.004;
  const FlightState f = flap.flight_state(t);
  EXPECT_NEAR(f.stream.inflow.lambda_free, mu * std::sin(-0.04), 1e-15);  // the given shaft angle
  RotorLoads L;
  L.force = Eigen::Vector3d(0.0, 0.0, 0.0075);
  L.moment = Eigen::Vector3d(3e-5, -2e-5, 0.0);
  const Eigen::VectorXd r = flap.residuals(t, L, Eigen::Vector2d(0.013, -0.021));
  EXPECT_NEAR(r[0], (0.0075 - 0.007) / 0.007, 1e-15);
  EXPECT_DOUBLE_EQ(r[1], 0.013);
  EXPECT_DOUBLE_EQ(r[2], -0.021);
  ts.target = model::WindTunnelTarget::HubMoments;
  const TrimProblem mom(eq, ts, mu);
  EXPECT_FALSE(mom.uses_flapping());
  const Eigen::VectorXd rm = mom.residuals(t, L, Eigen::Vector2d(0.013, -0.021));
  EXPECT_NEAR(rm[1], 3e-5 / 0.007, 1e-15);
  EXPECT_NEAR(rm[2], -2e-5 / 0.007, 1e-15);
  EXPECT_NEAR(rm[3], r[3], 1e-15);
}

TEST(TrimProblem, PrescribedControlsSolveOnlyTheInflow) {
  const SmallBlade b;
  const BladeEquations eq = b.equations();
  model::TrimSpec ts;
  ts.kind = model::TrimKind::Prescribed;
  ts.theta0 = 0.1, ts.theta1c = 0.02, ts.theta1s = -0.03, ts.shaft_angle = 0.05;
  const TrimProblem tp(eq, ts, 0.2);
  ASSERT_EQ(tp.size(), 1);
  const FlightState f = tp.flight_state(Eigen::VectorXd::Constant(1, 0.02));
  EXPECT_DOUBLE_EQ(f.controls.theta0, 0.1);
  EXPECT_DOUBLE_EQ(f.controls.theta1s, -0.03);
  EXPECT_DOUBLE_EQ(f.stream.inflow.lambda_induced, 0.02);
  // INFLOW GIVEN and NONE: nothing to solve, the flight state is fixed.
  ts.inflow = model::InflowModel::Given;
  ts.given_inflow = 0.031;
  const TrimProblem given(eq, ts, 0.2);
  EXPECT_EQ(given.size(), 0);
  EXPECT_DOUBLE_EQ(given.flight_state(Eigen::VectorXd()).stream.inflow.lambda_induced, 0.031);
  EXPECT_EQ(given.residuals(Eigen::VectorXd(), RotorLoads{}, Eigen::Vector2d::Zero()).size(), 0);
  ts.inflow = model::InflowModel::None;
  EXPECT_DOUBLE_EQ(TrimProblem(eq, ts, 0.2).flight_state(Eigen::VectorXd()).stream.inflow.lambda_induced, 0.0);
}

TEST(TrimProblem, StartIsTheHoverBladeElementMomentumCollective) {
  const SmallBlade b;
  const BladeEquations eq = b.equations();
  model::TrimSpec ts;
  ts.weight_coefficient = 0.005;
  const TrimProblem tp(eq, ts, 0.1);
  // theta0 = 6 C_T / (sigma a) + 3/2 lambda_h with lambda_h = sqrt(C_T / 2) (Johnson, Helicopter Theory, 2-5).
  const double sigma = b.rotor.solidity(), a = b.rotor.airfoil.lift_slope, lh = std::sqrt(0.005 / 2.0);
  EXPECT_NEAR(tp.initial_guess()[0], 6.0 * 0.005 / (sigma * a) + 1.5 * lh, 1e-15);
  EXPECT_NEAR(tp.initial_guess()[5], lh, 1e-15);
}

TEST(TrimProblem, DreesInflowCarriesTheWakeSkewGradients) {
  const SmallBlade b;
  const BladeEquations eq = b.equations();
  model::TrimSpec ts;
  ts.kind = model::TrimKind::WindTunnel;
  ts.inflow = model::InflowModel::Drees;
  ts.shaft_angle = 0.0;
  const TrimProblem tp(eq, ts, 0.3);
  Eigen::VectorXd t(4);
  t << 0.1, 0.0, 0.0, 0.01;
  const FlightState f = tp.flight_state(t);
  // Drees' coefficients (aero/inflow.hpp, tested there) of the edgewise advance ratio and the
  // total inflow: with the shaft upright, mu and lambda_i.
  const aero::DreesCoefficients k = aero::drees_coefficients(0.3, 0.01);
  EXPECT_DOUBLE_EQ(f.stream.inflow.kx, k.kx);
  EXPECT_DOUBLE_EQ(f.stream.inflow.ky, k.ky);
  EXPECT_GT(k.kx, 0.5);  // a skewed wake: more inflow at the back of the disk
}

}  // namespace
}  // namespace imra::solve
