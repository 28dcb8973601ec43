// The attached-flow airfoil states in the extra-state block of the blade equations
// (doc/theory/unsteady-airfoil.md, "Coupling to the blade" and "Linearization").
#include <gtest/gtest.h>

#include <cmath>

#include "aero/airfoil_table.hpp"
#include "aero/dynamic_inflow.hpp"
#include "solve/blade_equations.hpp"
#include "solve/extra_states_check.hpp"
#include "solve/test_blade.hpp"

namespace imra::solve {
namespace {

BladeEquations with_states(const test::Blade& b, int stations, bool inflow = false,
                           const aero::AirfoilTable* table = nullptr, double tip_mach = 0.0,
                           model::JacobianMethod jacobian = model::JacobianMethod::Analytic) {
  model::StructuralOptions so;
  so.path = model::StructuralPath::Explicit;
  so.jacobian = jacobian;
  AeroOptions ao;
  ao.airfoil_states = stations;
  if (inflow) ao.inflow_states = aero::pitt_peters_labels();
  ao.table = table;
  ao.tip_mach = tip_mach;
  return BladeEquations(b.rotor, b.modes, b.basis, 8, so, ao);
}

// Forward flight at mu = 0.3 with cyclic pitch and Drees inflow (and inflow-state equations for the
// blades that carry them).
FlightState flight(const test::Blade& b) { return test::flight_with_inflow_equations(b, 0.3); }

// The state matrix against central differences of the nonlinear state rate in every direction, row
// block by row block against its own scale, and the linearization exact at its point.
void check_state_matrix(const BladeEquations& eq, const FlightState& f) {
  const int n = eq.size(), N = eq.state_size(), a = eq.airfoil_offset(), m = eq.airfoil_count();
  Eigen::VectorXd x(N);
  for (int i = 0; i < N; ++i) x[i] = 0.01 * std::sin(1.0 + 2.3 * i);
  for (int i = 0; i < m; ++i) x[a + i] = 0.004 * std::cos(0.7 * i);  // deficits of a few tenths of a degree
  for (double psi : {0.3, 2.0, 4.4}) {
    const Eigen::VectorXd fx = eq.state_rate(x, psi, f);
    const StateLinearization s = eq.linearize_state(x, fx, psi, f);
    EXPECT_LT((s.A * x + s.b - fx).cwiseAbs().maxCoeff(), 1e-10 * fx.cwiseAbs().maxCoeff());
    Eigen::MatrixXd D(N, N);
    for (int j = 0; j < N; ++j) {
      const double h = 1e-6;
      Eigen::VectorXd xp = x, xm = x;
      xp[j] += h, xm[j] -= h;
      D.col(j) = (eq.state_rate(xp, psi, f) - eq.state_rate(xm, psi, f)) / (2 * h);
    }
    const double sy = s.A.middleRows(n, n).cwiseAbs().maxCoeff(), sa = s.A.middleRows(a, m).cwiseAbs().maxCoeff();
    EXPECT_LT((s.A.middleRows(n, n) - D.middleRows(n, n)).cwiseAbs().maxCoeff(), 2e-7 * sy) << psi;
    EXPECT_LT((s.A.middleRows(a, m) - D.middleRows(a, m)).cwiseAbs().maxCoeff(), 2e-7 * sa) << psi;
    if (eq.inflow_count()) {
      const double sw = s.A.middleRows(2 * n, 3).cwiseAbs().maxCoeff();
      EXPECT_LT((s.A.middleRows(2 * n, 3) - D.middleRows(2 * n, 3)).cwiseAbs().maxCoeff(), 2e-7 * sw) << psi;
      // The inflow states drive the airfoil states (through the angle of attack) and are driven by them.
      EXPECT_GT(s.A.block(a, 2 * n, m, 3).cwiseAbs().maxCoeff(), 1e-4 * sa);
      EXPECT_GT(s.A.block(2 * n, a, 3, m).cwiseAbs().maxCoeff(), 1e-4 * sw);
    }
    // The airfoil states move the blade and the blade drives them.
    EXPECT_GT(s.A.block(n, a, n, m).cwiseAbs().maxCoeff(), 1e-3 * sy);
    EXPECT_GT(s.A.block(a, 0, m, 2 * n).cwiseAbs().maxCoeff(), 1e-3 * sa);
    // The state equations' residual vanishes at (x, f(x)).
    const BladeEvaluation ev = eq.evaluate_state(x, fx, psi, f);
    ASSERT_EQ(ev.residual.size(), n + eq.extra_states());
    EXPECT_LT(ev.residual.cwiseAbs().maxCoeff(), 1e-10);
  }
}

}  // namespace

TEST(AirfoilStates, StateMatrixIsTheDerivativeOfTheStateRate) {
  const test::Blade b = test::baseline();
  const BladeEquations eq = with_states(b, 3);
  ASSERT_EQ(eq.extra_states(), 6);
  ASSERT_EQ(eq.airfoil_offset(), 2 * eq.size());
  check_state_matrix(eq, flight(b));
}

// With the inflow states beside them and the compressible time constants (beta^2 at the station's Mach
// number): with a C81 table on the AD path, and on the finite-difference Jacobian path (STRUCT JACOBIAN
// FD) with the linear airfoil (the table is piecewise linear in alpha: the blade's central differences
// of step 5e-6 in (y, y', y'') would straddle its kinks).
TEST(AirfoilStates, StateMatrixWithInflowStatesAndTable) {
  const test::Blade b = test::baseline();
  const aero::AirfoilTable table =
      aero::AirfoilTable::read_c81(std::string(IMRA_SOURCE_DIR) + "/decks/airfoils/synthetic0012.c81");
  {
    SCOPED_TRACE("AD, C81 table");
    const BladeEquations eq = with_states(b, 2, true, &table, 0.6, model::JacobianMethod::Analytic);
    ASSERT_EQ(eq.extra_states(), 3 + 4);
    ASSERT_EQ(eq.airfoil_offset(), 2 * eq.size() + 3);
    check_state_matrix(eq, flight(b));
  }
  {
    SCOPED_TRACE("FD, linear airfoil");
    check_state_matrix(with_states(b, 2, true, nullptr, 0.6, model::JacobianMethod::FiniteDifference), flight(b));
  }
}

// Zero airfoil states are the quasi-steady blade: the same residual, hub loads and blade rows of A to
// the last bit; the response without the states (x of size 2n) is read as zero states.
TEST(AirfoilStates, ZeroStatesAreTheQuasiSteadyBlade) {
  const test::Blade b = test::baseline();
  const BladeEquations with = with_states(b, 4), without = with_states(b, 0);
  test::expect_zero_extra_states_are_the_blade_without_them(with, without, flight(b), 8);
  const int n = with.size();
  const std::vector<std::string> labels = with.exponent_labels();
  ASSERT_EQ(static_cast<int>(labels.size()), n + 8);
  EXPECT_EQ(labels[static_cast<size_t>(n)], "AIRF1");
  EXPECT_EQ(labels[static_cast<size_t>(n + 7)], "AIRF8");
  // Four equal strips of the blade, their stations in the middle.
  const auto st = with.airfoil_stations();
  ASSERT_EQ(st.size(), 4u);
  const double x0b = st.front().from, L = st.back().to - x0b;
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(st[k].from, x0b + L * k / 4.0, 1e-14);
    EXPECT_NEAR(st[k].x, x0b + L * (k + 0.5) / 4.0, 1e-14);
  }
}

// The zero-frequency limit: in hover the blade's steady equilibrium (y' = y'' = 0) with zero airfoil
// states is an equilibrium of the blade with the states (their rates vanish, A_i alpha' = 0, and the
// blade's accelerations are the quasi-steady blade's).
TEST(AirfoilStates, HoverEquilibriumIsTheQuasiSteadyOne) {
  const test::Blade b = test::baseline();
  const BladeEquations with = with_states(b, 4), without = with_states(b, 0);
  FlightState f;
  f.controls = {0.15, 0.0, 0.0};
  f.stream.inflow = {0.05, 0.0, 0.0, 0.0};
  const int n = with.size();
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd y = z;
  for (int it = 0; it < 12; ++it) {
    const BladeLinearization L = without.linearize(y, z, z, 0.0, f);
    y -= L.K.partialPivLu().solve(L.residual);
  }
  ASSERT_LT(without.evaluate(y, z, z, 0.0, f).residual.cwiseAbs().maxCoeff(), 1e-13);
  for (double psi : {0.0, 1.3}) {
    const Eigen::VectorXd r0 = without.state_rate(without.state(y, z), psi, f);
    const Eigen::VectorXd r1 = with.state_rate(with.state(y, z), psi, f);
    EXPECT_LT(r0.cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT(r1.cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((r1.head(2 * n) - r0).cwiseAbs().maxCoeff(), 1e-14);
  }
}

// A blade in vacuum (no loads: the states do not move it) keeps its airfoil states' equations: at rest
// and undeformed, d_i' = -sigma b_i d_i with sigma = 2 U / c, U = x Omega R the station's speed: the
// states' exponents -2 b_i x / c per rev (the time in psi reduced by the local speed).
TEST(AirfoilStates, FrozenBladeRatesAreTwoBUOverC) {
  const test::Blade b = test::baseline();
  model::StructuralOptions so;
  so.path = model::StructuralPath::Explicit;
  so.jacobian = model::JacobianMethod::Analytic;
  AeroOptions ao;
  ao.airfoil_states = 3;
  ao.aerodynamics = false;
  const BladeEquations eq(b.rotor, b.modes, b.basis, 8, so, ao);
  const FlightState f;
  const Eigen::VectorXd x = Eigen::VectorXd::Zero(eq.state_size());
  const StateLinearization s = eq.linearize_state(x, eq.state_rate(x, 0.4, f), 0.4, f);
  const auto st = eq.airfoil_stations();
  const aero::IndicialCoefficients c;
  const int a = eq.airfoil_offset(), m = eq.airfoil_count();
  Eigen::MatrixXd expect = Eigen::MatrixXd::Zero(m, m);
  for (size_t k = 0; k < st.size(); ++k) {
    const double sigma = 2.0 * st[k].x / st[k].chord;
    expect(2 * k, 2 * k) = -sigma * c.b1, expect(2 * k + 1, 2 * k + 1) = -sigma * c.b2;
  }
  EXPECT_LT((s.A.block(a, a, m, m) - expect).cwiseAbs().maxCoeff(), 1e-12 * expect.cwiseAbs().maxCoeff());
  EXPECT_EQ(s.A.block(0, a, 2 * eq.size(), m).cwiseAbs().maxCoeff(), 0.0);  // no loads: the blade does not see them
}

}  // namespace imra::solve
