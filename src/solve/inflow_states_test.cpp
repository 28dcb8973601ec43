// The Pitt–Peters inflow states in the extra-state block of the blade equations
// (doc/theory/dynamic-inflow.md, "The state equations" and "Linearization").
#include <gtest/gtest.h>

#include <cmath>

#include "aero/dynamic_inflow.hpp"
#include "solve/blade_equations.hpp"
#include "solve/parallel_equations.hpp"
#include "solve/periodic_response.hpp"
#include "solve/quasilinearization.hpp"
#include "solve/extra_states_check.hpp"
#include "solve/test_blade.hpp"

namespace imra::solve {
namespace {

BladeEquations with_states(const test::Blade& b, bool states) {
  model::StructuralOptions so;
  so.path = model::StructuralPath::Explicit;
  so.jacobian = model::JacobianMethod::Analytic;
  AeroOptions ao;
  if (states) ao.inflow_states = aero::pitt_peters_labels();
  return BladeEquations(b.rotor, b.modes, b.basis, 8, so, ao);
}

// Forward flight at mu = 0.2 with cyclic pitch, Drees inflow and the inflow-state equations of
// the same flow; every closure weight nonzero so that all the coupling blocks are exercised.
FlightState flight(const test::Blade& b) { return test::flight_with_inflow_equations(b, 0.2); }

}  // namespace

// The state matrix A (linearize_state) against central differences of the nonlinear state
// rate f(psi, x) (state_rate, which solves the blade's accelerations and then the inflow equations
// on their own), in every one of the 2n + 3 directions; and the linearization is exact at its
// point: A x + b = f(x).
TEST(InflowStates, StateMatrixIsTheDerivativeOfTheStateRate) {
  const test::Blade b = test::baseline();
  const BladeEquations eq = with_states(b, true);
  ASSERT_EQ(eq.extra_states(), 3);
  ASSERT_EQ(eq.state_size(), 2 * eq.size() + 3);
  const FlightState f = flight(b);
  const int n = eq.size(), N = eq.state_size();
  Eigen::VectorXd x(N);
  for (int i = 0; i < N; ++i) x[i] = 0.01 * std::sin(1.0 + 2.3 * i);
  x.tail(3) << 0.004, -0.002, 0.003;
  for (double psi : {0.3, 2.0}) {
    const Eigen::VectorXd fx = eq.state_rate(x, psi, f);
    const StateLinearization s = eq.linearize_state(x, fx, psi, f);
    EXPECT_LT((s.A * x + s.b - fx).cwiseAbs().maxCoeff(), 1e-10 * fx.cwiseAbs().maxCoeff());
    EXPECT_LT((s.rate(x) - fx).cwiseAbs().maxCoeff(), 1e-10 * fx.cwiseAbs().maxCoeff());
    Eigen::MatrixXd D(N, N);
    for (int j = 0; j < N; ++j) {
      const double h = 1e-6;
      Eigen::VectorXd xp = x, xm = x;
      xp[j] += h, xm[j] -= h;
      D.col(j) = (eq.state_rate(xp, psi, f) - eq.state_rate(xm, psi, f)) / (2 * h);
    }
    // Rows of the blade's accelerations and of the inflow states, each against its own scale.
    const double sy = s.A.middleRows(n, n).cwiseAbs().maxCoeff(), sw = s.A.bottomRows(3).cwiseAbs().maxCoeff();
    EXPECT_LT((s.A.middleRows(n, n) - D.middleRows(n, n)).cwiseAbs().maxCoeff(), 2e-7 * sy) << psi;
    EXPECT_LT((s.A.bottomRows(3) - D.bottomRows(3)).cwiseAbs().maxCoeff(), 2e-7 * sw) << psi;
    // The inflow states do move the blade (R_w) and the blade drives them.
    EXPECT_GT(s.A.block(n, 2 * n, n, 3).cwiseAbs().maxCoeff(), 1e-3 * sy);
    EXPECT_GT(s.A.block(2 * n, 0, 3, 2 * n).cwiseAbs().maxCoeff(), 1e-3 * sw);
    // The state equations' residual vanishes at (x, f(x)): the n blade rows and the 3 inflow rows.
    const BladeEvaluation ev = eq.evaluate_state(x, fx, psi, f);
    ASSERT_EQ(ev.residual.size(), n + 3);
    EXPECT_LT(ev.residual.cwiseAbs().maxCoeff(), 1e-10);
  }
}

// Zero inflow states are the blade without them: the same residual and hub loads to the last bit,
// and the blade rows of A are the blade's own A.
TEST(InflowStates, ZeroStatesAreTheBladeWithoutThem) {
  const test::Blade b = test::baseline();
  const BladeEquations with = with_states(b, true), without = with_states(b, false);
  test::expect_zero_extra_states_are_the_blade_without_them(with, without, flight(b), 3);
  const int n = with.size();
  const std::vector<std::string> labels = with.exponent_labels();
  ASSERT_EQ(static_cast<int>(labels.size()), n + 3);
  EXPECT_EQ(labels[static_cast<size_t>(n)], "INFL0");
  EXPECT_EQ(labels[static_cast<size_t>(n + 2)], "INFL1S");
}

// The inflow loads of the closure: with weights (k_T, k_M), C_T = k_T F_z / (pi rho) and the moments
// are the blade's flap moment m = -M_y resolved at its azimuth, (C_c, C_s) = k_M (m cos psi, m sin psi) /
// (pi rho) for a blade whose hub moment is about its own y axis only; and the aerodynamic hub loads are
// the total loads of a blade in vacuum subtracted from the total with air.
TEST(InflowStates, ClosureLoadsAndTheAerodynamicHubLoads) {
  const test::Blade b = test::baseline();
  const BladeEquations eq = with_states(b, true);
  const FlightState f = flight(b);
  HubLoads h;
  h.force = {0.3, 0.1, 0.02};
  h.moment = {0.0, -0.015, 0.001};
  const double psi = 0.9, k = 1.0 / (M_PI * b.rotor.air_density), N = b.rotor.n_blades;
  const Eigen::Vector3d C = eq.inflow_loads(h, psi, f);
  EXPECT_NEAR(C[0], N * k * 0.02, 1e-16);
  EXPECT_NEAR(C[1], N * k * 0.015 * std::cos(psi), 1e-16);
  EXPECT_NEAR(C[2], N * k * 0.015 * std::sin(psi), 1e-16);

  model::StructuralOptions so;
  so.path = model::StructuralPath::Explicit;
  so.jacobian = model::JacobianMethod::Analytic;
  AeroOptions vac;
  vac.aerodynamics = false;
  const BladeEquations vacuum(b.rotor, b.modes, b.basis, 8, so, vac);
  const int n = eq.size();
  Eigen::VectorXd y(n), yd(n), ydd(n);
  for (int i = 0; i < n; ++i) y[i] = 0.01 * std::cos(i), yd[i] = 0.02 * std::sin(i), ydd[i] = 0.003 * i;
  const HubLoads a = eq.aerodynamic_hub_loads(y, yd, ydd, psi, f);
  const HubLoads t = eq.evaluate(y, yd, ydd, psi, f).hub, v = vacuum.evaluate(y, yd, ydd, psi, f).hub;
  EXPECT_LT((a.force - (t.force - v.force)).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((a.moment - (t.moment - v.moment)).cwiseAbs().maxCoeff(), 1e-15);
  // The undeformed blade lifts: the thrust is +z, and its flap moment -M_y is positive.
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
  const HubLoads a0 = eq.aerodynamic_hub_loads(z, z, z, psi, f);
  EXPECT_GT(a0.force[2], 0.0);
  EXPECT_GT(-a0.moment[1], 0.0);
}

}  // namespace imra::solve

namespace imra::solve {

// The state matrices with the inflow states on 1 and on 2 threads are the same numbers (each
// azimuth is linearized on its own; doc/parallel.md).
TEST(InflowStates, StateMatricesDoNotDependOnTheThreads) {
  const test::Blade b = test::baseline();
  const BladeEquations eq = with_states(b, true);
  FlightState f = flight(b);
  f.inflow_states.thrust_weight = 0.0;
  f.inflow_states.moment_weight = 0.5 * b.rotor.n_blades;
  PeriodicResponse r;
  const int N = 8, n = eq.size();
  for (int j = 0; j < N; ++j) r.psi.push_back(2 * M_PI * j / N);
  r.y = Eigen::MatrixXd::Zero(n, N), r.yd = r.y, r.ydd = r.y;
  for (int j = 0; j < N; ++j) r.y(0, j) = 0.01 * std::cos(r.psi[static_cast<size_t>(j)]);
  const ParallelEquations one(1), two(2);
  const std::vector<Eigen::MatrixXd> a = state_matrices(eq, f, r, &one), c = state_matrices(eq, f, r, &two);
  ASSERT_EQ(a.front().rows(), 2 * n + 3);
  for (int j = 0; j < N; ++j) EXPECT_EQ((a[static_cast<size_t>(j)] - c[static_cast<size_t>(j)]).cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace imra::solve
