#pragma once
// Test support: the check every extra-state block of the blade equations (inflow states, airfoil
// states) must pass: with its states at zero the blade is the blade without them, to the last bit.
#include <gtest/gtest.h>

#include <cmath>

#include "aero/dynamic_inflow.hpp"
#include "solve/blade_equations.hpp"
#include "solve/test_blade.hpp"

namespace imra::solve::test {

// Forward flight at advance ratio mu with cyclic pitch, Drees inflow and the Pitt-Peters inflow-state
// equations of a nearby flow (for the blades that carry them), every closure weight nonzero so that all
// the coupling blocks are exercised.
inline FlightState flight_with_inflow_equations(const Blade& b, double mu) {
  FlightState f;
  f.controls = {0.15, 0.02, -0.05};
  f.stream.mu_x = mu;
  f.stream.inflow = {-0.01, 0.04, 0.6, -0.4};
  const aero::PittPeters p = aero::pitt_peters({mu, 0.03, 0.04});
  f.inflow_states.model = aero::pitt_peters_states(p);
  f.inflow_states.reference = Eigen::Vector3d(0.005, 0.0002, -0.0001);
  f.inflow_states.thrust_weight = b.rotor.n_blades;
  f.inflow_states.moment_weight = b.rotor.n_blades;
  return f;
}

// `with` carries `extra` first-order states, `without` none; at a state (y, y', y'') of the blade at
// azimuth 0.7: the same residual and hub loads, the blade rows of A the blade's own A, and a state of
// size 2n (a response without the states) read as zero states.
inline void expect_zero_extra_states_are_the_blade_without_them(const BladeEquations& with,
                                                                const BladeEquations& without,
                                                                const FlightState& f, int extra) {
  EXPECT_EQ(without.extra_states(), 0);
  ASSERT_EQ(with.extra_states(), extra);
  const int n = with.size();
  Eigen::VectorXd y(n), yd(n), ydd(n);
  for (int i = 0; i < n; ++i) y[i] = 0.01 * std::cos(i), yd[i] = 0.02 * std::sin(i), ydd[i] = 0.003 * i;
  const Eigen::VectorXd x0 = without.state(y, yd), xd0 = without.state(yd, ydd);
  const Eigen::VectorXd x1 = with.state(y, yd), xd1 = with.state(yd, ydd);
  ASSERT_EQ(x1.size(), 2 * n + extra);
  const BladeEvaluation e0 = without.evaluate_state(x0, xd0, 0.7, f), e1 = with.evaluate_state(x1, xd1, 0.7, f);
  EXPECT_EQ((e0.residual - e1.residual.head(n)).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((e0.hub.force - e1.hub.force).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((e0.hub.moment - e1.hub.moment).cwiseAbs().maxCoeff(), 0.0);
  const StateLinearization l0 = without.linearize_state(x0, xd0, 0.7, f), l1 = with.linearize_state(x1, xd1, 0.7, f);
  EXPECT_EQ((l0.A - l1.A.topLeftCorner(2 * n, 2 * n)).cwiseAbs().maxCoeff(), 0.0);
  const StateLinearization l2 = with.linearize_state(x0, xd0, 0.7, f);
  EXPECT_EQ((l2.A - l1.A).cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace imra::solve::test
