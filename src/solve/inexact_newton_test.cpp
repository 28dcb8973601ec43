// Quasilinearization's inexact linear solves (doc/theory/periodic-response.md, "Inexact linear
// solves"): the linear periodic solve of an iterate at a tolerance proportional to its residual
// reaches the response of the solves at the fixed tight tolerance, to the QL tolerance, in as many
// iterations, with the quadratic convergence kept.
#include <gtest/gtest.h>

#include <cmath>

#include "solve/fourier.hpp"
#include "solve/periodic_response.hpp"
#include "solve/quasilinearization.hpp"
#include "solve/test_blade.hpp"

namespace imra::solve {

TEST(InexactNewton, SameResponseAndIterationsAsTheTightSolves) {
  const test::Blade b = test::baseline();
  const BladeEquations eq = test::explicit_equations(b);
  FlightState f;
  f.controls = {0.15, 0.02, -0.05};
  f.stream.mu_x = 0.3;
  f.stream.inflow.lambda_induced = 0.03;
  QuasilinearizationOptions o;
  o.azimuths = 36;
  o.tolerance = 1e-8;
  PeriodicResponse start;
  start.psi = uniform_azimuths(o.azimuths);
  start.y = Eigen::MatrixXd::Zero(eq.size(), o.azimuths), start.yd = start.y, start.ydd = start.y;
  const PeriodicResponse inexact = quasilinearization(eq, f, start, o);
  o.forcing = 0.0;
  const PeriodicResponse tight = quasilinearization(eq, f, start, o);
  ASSERT_TRUE(inexact.converged);
  ASSERT_TRUE(tight.converged);
  EXPECT_EQ(inexact.history.size(), tight.history.size());
  EXPECT_LT((inexact.y - tight.y).cwiseAbs().maxCoeff(), o.tolerance);
  EXPECT_LT((inexact.yd - tight.yd).cwiseAbs().maxCoeff(), o.tolerance);
  EXPECT_LT(max_residual(eq, inexact, f), o.tolerance);
  // Quadratic: each residual below 0.1 at most 50 times the square of the previous one.
  for (size_t k = 1; k < inexact.history.size(); ++k)
    if (inexact.history[k - 1].residual < 0.1)
      EXPECT_LT(inexact.history[k].residual, 50 * std::pow(inexact.history[k - 1].residual, 2)) << k;
}

}  // namespace imra::solve
