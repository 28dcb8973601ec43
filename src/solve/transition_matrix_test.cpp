#include "solve/fourier.hpp"
#include "solve/transition_matrix.hpp"
#include "solve/magnus_transition.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "solve/parallel_for.hpp"
#include "solve/solver_error.hpp"

namespace imra::solve {

namespace {
// Undamped oscillator x'' + w^2 x = 0 as x' = A x: Phi(t) = [cos wt, sin wt / w; -w sin wt, cos wt].
PeriodicMatrix oscillator(double w) {
  return [w](double, Eigen::MatrixXd& A) {
    A.resize(2, 2);
    A << 0.0, 1.0, -w * w, 0.0;
  };
}
// A row equal at every sample stays exactly that row; a row sampled from a trigonometric
// polynomial below the Nyquist limit is reproduced between the samples to round-off.
TEST(PeriodicInterpolant, KeepsConstantRowsAndInterpolatesTheOthers) {
  const int N = 24;
  std::vector<Eigen::MatrixXd> samples;
  auto exact = [](double p) {
    Eigen::MatrixXd A(3, 2);
    A << 0.1, 1.0, 1.0 + 0.3 * std::cos(2 * p), -0.2 * std::sin(5 * p) + 0.05 * std::cos(p), 0.0, 0.0;
    return A;
  };
  for (int j = 0; j < N; ++j) samples.push_back(exact(2 * std::numbers::pi * j / N));
  const PeriodicInterpolant I(samples);
  ASSERT_EQ(I.varying_rows(), std::vector<int>{1});
  Eigen::MatrixXd out;
  for (double p : {0.0, 0.37, 1.9, 4.4}) {
    I.evaluate(p, out);
    EXPECT_EQ(out(0, 0), 0.1);
    EXPECT_EQ(out(0, 1), 1.0);
    EXPECT_EQ(out(2, 0), 0.0);
    EXPECT_NEAR(out(1, 0), exact(p)(1, 0), 1e-14);
    EXPECT_NEAR(out(1, 1), exact(p)(1, 1), 1e-14);
  }
}

}  // namespace

// The closed form at every requested azimuth.
TEST(TransitionMatrix, OscillatorMatchesClosedForm) {
  const double w = 1.3;
  std::vector<double> t;
  for (int k = 1; k <= 8; ++k) t.push_back(2 * std::numbers::pi * k / 8);
  OdeOptions o;
  o.relative_tolerance = 1e-11;
  o.absolute_tolerance = 1e-13;
  const TransitionHistory h = transition_history(oscillator(w), 2, t, o, 2);
  ASSERT_EQ(h.phi.size(), t.size());
  EXPECT_GT(h.steps, 0);
  for (size_t k = 0; k < t.size(); ++k) {
    Eigen::Matrix2d ref;
    ref << std::cos(w * t[k]), std::sin(w * t[k]) / w, -w * std::sin(w * t[k]), std::cos(w * t[k]);
    EXPECT_LT((h.phi[k] - ref).cwiseAbs().maxCoeff(), 1e-8) << "t = " << t[k];
  }
}

namespace {
// A damped, periodically forced chain of five coupled oscillators (10 states: two column
// blocks), with frequencies from 1 to 9 per rev.
PeriodicMatrix chain() {
  return [](double psi, Eigen::MatrixXd& M) {
    const int m = 5;
    M = Eigen::MatrixXd::Zero(2 * m, 2 * m);
    M.topRightCorner(m, m).setIdentity();
    for (int i = 0; i < m; ++i) {
      const double w = 1.0 + 2.0 * i;
      M(m + i, i) = -w * w * (1.0 + 0.1 * std::cos(psi));
      M(m + i, m + i) = -0.05 * w;
      if (i + 1 < m) M(m + i, i + 1) = M(m + i + 1, i) = 0.3 * std::sin(psi + i);
    }
  };
}
}  // namespace

// Column blocks run in parallel give the same numbers as one thread, bit for bit.
TEST(TransitionMatrix, ThreadsDoNotChangeTheResult) {
  ASSERT_EQ(transition_column_blocks(10), 2);
  const std::vector<double> t{1.0, 2.0 * std::numbers::pi};
  const TransitionHistory one = transition_history(chain(), 10, t, {}, 1), three = transition_history(chain(), 10, t, {}, 3);
  for (size_t k = 0; k < t.size(); ++k) EXPECT_EQ((one.phi[k] - three.phi[k]).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(one.steps, three.steps);
}

// The column blocks (Adams, functional iteration) against the column-by-column integrator
// (Adams, Newton with the exact Jacobian) at a tolerance a hundred times tighter: a second method.
TEST(TransitionMatrix, ColumnBlocksAgreeWithColumnByColumn) {
  OdeOptions o;
  o.relative_tolerance = 1e-11;
  o.absolute_tolerance = 1e-13;
  OdeOptions tight = o;
  tight.relative_tolerance = 1e-13;
  tight.absolute_tolerance = 1e-15;
  const std::vector<double> t{2.0 * std::numbers::pi};
  const TransitionHistory blocks = transition_history(chain(), 10, t, o, 2);
  const TransitionHistory columns = transition_history(chain(), 10, t, tight, 2, {.column_blocks = 10, .newton = true});
  const double scale = columns.phi[0].cwiseAbs().maxCoeff();
  EXPECT_LT((blocks.phi[0] - columns.phi[0]).cwiseAbs().maxCoeff(), 1e-8 * scale);
  EXPECT_THROW(transition_history(chain(), 10, t, o, 2, {.column_blocks = 2, .newton = true}), std::invalid_argument);
}

// A CVODE failure names the columns of the failing block (here: too few steps allowed).
TEST(TransitionMatrix, FailureNamesTheColumns) {
  OdeOptions o;
  o.max_steps = 3;
  try {
    transition_history(oscillator(20.0), 2, {2 * std::numbers::pi}, o, 1);
    FAIL() << "expected a SolverError";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("columns 0-1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("CV_TOO_MUCH_WORK"), std::string::npos) << e.what();
  }
}

// parallel_for visits every index once and rethrows the lowest failing index's exception.
TEST(ParallelFor, EveryIndexOnceAndFirstErrorRethrown) {
  std::vector<int> seen(17, 0);
  parallel_for(17, 4, [&](int i) { ++seen[static_cast<size_t>(i)]; });
  for (int s : seen) EXPECT_EQ(s, 1);
  try {
    parallel_for(10, 3, [](int i) {
      if (i == 4 || i == 7) throw std::runtime_error("index " + std::to_string(i));
    });
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "index 4");
  }
}

// The Magnus integrator (solve/magnus_transition.hpp): exact for a constant A whatever the step
// (the oscillator's closed form to round-off, at both orders, also where the balancing of the
// state scales matters), fourth and sixth order on a periodic A (halving the step divides the
// error by about 16 and 64), and within its tolerance of the column-by-column Adams integrator
// at rtol 1e-13 on the periodic chain; a tolerance it cannot reach is reported with its history.
TEST(MagnusTransition, ExactForConstantCoefficients) {
  const double w = 9.3;  // stiff for the step: 64 steps per period, w h = 0.9
  std::vector<double> t;
  for (int k = 1; k <= 8; ++k) t.push_back(2 * std::numbers::pi * k / 8);
  OdeOptions o;
  o.relative_tolerance = 1e-12;
  o.absolute_tolerance = 1e-14;
  for (int order : {4, 6}) {
    const TransitionHistory h = magnus_transition_history(oscillator(w), 2, t, o, {.order = order});
    EXPECT_EQ(h.steps, 64 + 128);  // the first doubling already agrees
    for (size_t k = 0; k < t.size(); ++k) {
      Eigen::Matrix2d ref;
      ref << std::cos(w * t[k]), std::sin(w * t[k]) / w, -w * std::sin(w * t[k]), std::cos(w * t[k]);
      EXPECT_LT((h.phi[k] - ref).cwiseAbs().maxCoeff(), 1e-12) << "order " << order << ", t = " << t[k];
    }
  }
  // w = 300: A's entries range over w^2 = 9e4 and 1; the balanced exponential keeps the closed
  // form to round-off relative to each entry's size (|Phi_21| = w, |Phi_12| = 1/w).
  const double W = 300.0;
  const TransitionHistory h = magnus_transition_history(oscillator(W), 2, {2 * std::numbers::pi}, o);
  const double c = std::cos(W * 2 * std::numbers::pi), s = std::sin(W * 2 * std::numbers::pi);
  EXPECT_NEAR(h.phi[0](0, 0), c, 1e-11);
  EXPECT_NEAR(h.phi[0](0, 1) * W, s, 1e-11);
  EXPECT_NEAR(h.phi[0](1, 0) / W, -s, 1e-11);
  EXPECT_NEAR(h.phi[0](1, 1), c, 1e-11);
}

TEST(MagnusTransition, FourthAndSixthOrderAndAgreesWithAdamsOnThePeriodicChain) {
  OdeOptions tight;
  tight.relative_tolerance = 1e-13;
  tight.absolute_tolerance = 1e-15;
  const std::vector<double> t{0.5 * std::numbers::pi, 2.0 * std::numbers::pi};
  const TransitionHistory ref = transition_history(chain(), 10, t, tight, 2, {.column_blocks = 10, .newton = true});
  // A fixed step count: with a tolerance anything meets, the first doubling (steps / 2 -> steps) is returned.
  auto fixed = [&](int steps, int order) {
    OdeOptions loose;
    loose.relative_tolerance = 1e300;
    return magnus_transition_history(chain(), 10, t, loose,
                                     {.initial_steps = steps / 2, .max_steps = steps, .order = order})
        .phi.back();
  };
  const double e1 = (fixed(256, 4) - ref.phi.back()).cwiseAbs().maxCoeff();
  const double e2 = (fixed(512, 4) - ref.phi.back()).cwiseAbs().maxCoeff();
  EXPECT_GT(e1 / e2, 12.0);
  EXPECT_LT(e1 / e2, 20.0);
  const double s1 = (fixed(64, 6) - ref.phi.back()).cwiseAbs().maxCoeff();
  const double s2 = (fixed(128, 6) - ref.phi.back()).cwiseAbs().maxCoeff();
  EXPECT_GT(s1 / s2, 48.0);
  EXPECT_LT(s1 / s2, 80.0);

  OdeOptions o;
  o.relative_tolerance = 1e-10;
  o.absolute_tolerance = 1e-12;
  const TransitionHistory m = magnus_transition_history(chain(), 10, t, o);
  for (size_t k = 0; k < t.size(); ++k) {
    const double scale = ref.phi[k].cwiseAbs().maxCoeff();
    EXPECT_LT((m.phi[k] - ref.phi[k]).cwiseAbs().maxCoeff(), 1e-9 * scale) << k;
  }

  o.relative_tolerance = 1e-16;  // below round-off
  o.absolute_tolerance = 0.0;
  try {
    magnus_transition_history(chain(), 10, t, o, {.initial_steps = 64, .max_steps = 256});
    FAIL() << "no error";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("tolerance not reached with 256 steps per period (steps: error estimate / "
                                         "tolerance, 128: "),
              std::string::npos)
        << e.what();
  }
}

// A coupling that all but vanishes at psi = 0 (a drive by sin psi, here its round-off 1e-18): the
// balancing is of the magnitudes over the period, so the state's scale is not pushed to the limits
// by the one azimuth, and Magnus meets its tolerance with Adams' transition matrix (a second method).
// Balancing on A(0) alone scaled the first state by 2^-256 and no step count met the tolerance.
TEST(MagnusTransition, BalancingOverThePeriodWhenACouplingVanishesAtZero) {
  const PeriodicMatrix A = [](double psi, Eigen::MatrixXd& M) {
    M.resize(3, 3);
    const double s = std::sin(psi) + 1e-18 * std::cos(psi);
    M << -0.2, 40.0 * s, 0.0,  //
        1.0 - 0.3 * std::sin(psi), -0.3, 1.0,  //
        0.0, -4.0, -0.1;
  };
  OdeOptions tight;
  tight.relative_tolerance = 1e-13;
  tight.absolute_tolerance = 1e-15;
  const std::vector<double> t{2.0 * std::numbers::pi};
  const TransitionHistory ref = transition_history(A, 3, t, tight, 1, {.column_blocks = 3, .newton = true});
  OdeOptions o;
  o.relative_tolerance = 1e-10;
  o.absolute_tolerance = 1e-12;
  const TransitionHistory m = magnus_transition_history(A, 3, t, o);
  EXPECT_LT((m.phi.back() - ref.phi.back()).cwiseAbs().maxCoeff(), 1e-9 * ref.phi.back().cwiseAbs().maxCoeff());
  EXPECT_LE(m.steps_per_period, 1024);
}

}  // namespace imra::solve
