// The inflow states of any finite-state model in the blade equations (aero/finite_state_inflow.hpp;
// doc/theory/dynamic-inflow.md, "Any finite-state model"): the inflow of the states against its
// definition sum_j a_j phi_j(r) t_j(psi) evaluated directly, the strip drive against the Pitt-Peters
// hub-loads drive it must equal where the two are the same integral, the drive's Jacobian (and so the
// inflow rows of A) against central differences, and the zero-state check of every extra-state block.
#include <gtest/gtest.h>

#include <cmath>

#include "aero/dynamic_inflow.hpp"
#include "aero/finite_state_inflow.hpp"
#include "aero/inflow.hpp"
#include "solve/extra_states_check.hpp"
#include "solve/test_blade.hpp"

namespace imra::solve {
namespace {

// A synthetic model of five states with harmonics 0..3, cosines and sines, shapes and drives of degree
// up to 4, and M, L^-1 of a stable system (not a published model: the block's mechanics).
aero::FiniteStateInflow synthetic_model() {
  aero::FiniteStateInflow m;
  m.states = {{0, false, {0.5, 0.0, -0.3}, {1.0, 0.0, 0.2}, "S0"},
              {1, false, {0.0, 1.2}, {0.0, 0.9, 0.0, 0.4}, "S1C"},
              {2, true, {0.0, 0.0, 0.7, 0.1}, {0.0, 0.0, 1.1}, "S2S"},
              {3, false, {0.0, 0.0, 0.0, 1.5}, {0.0, 0.0, 0.0, 0.8, 0.2}, "S3C"},
              {3, true, {0.0, 0.0, 0.0, -0.6, 0.9}, {0.0, 0.0, 0.0, 1.3}, "S3S"}};
  m.apparent_mass = Eigen::VectorXd::LinSpaced(5, 0.8, 0.1).asDiagonal();
  m.gain_inverse = Eigen::MatrixXd::Identity(5, 5) * 2.0;
  m.gain_inverse(0, 1) = 0.3, m.gain_inverse(1, 0) = -0.3;
  return m;
}

std::vector<std::string> labels(const aero::FiniteStateInflow& m) { return m.labels(); }

BladeEquations equations(const test::Blade& b, const std::vector<std::string>& inflow, int airfoil = 0) {
  model::StructuralOptions so;
  so.path = model::StructuralPath::Explicit;
  so.jacobian = model::JacobianMethod::Analytic;
  AeroOptions ao;
  ao.inflow_states = inflow;
  ao.airfoil_states = airfoil;
  return BladeEquations(b.rotor, b.modes, b.basis, 8, so, ao);
}

FlightState flight_with(const test::Blade& b, const aero::FiniteStateInflow& m) {
  FlightState f = test::flight_with_inflow_equations(b, 0.25);
  f.inflow_states.model = m;
  f.inflow_states.reference = Eigen::VectorXd::Constant(m.size(), 1e-4);
  return f;
}

// The baseline blade with a root offset and a precone, so that the strip drive's position
// X = e + (x - e + u) cos beta_p - w sin beta_p has every term.
test::Blade offset_preconed_blade() {
  test::Blade b = test::baseline();
  b.rotor.root_offset = 0.05;
  b.rotor.precone = 0.05;
  b.modes = fem::rotating_modes(b.rotor, 8, 0.0);
  b.basis = fem::select_modal_basis(b.modes, {});
  return b;
}

// A deflected state (y, y', y'') of the blade.
struct Deflected {
  Eigen::VectorXd y, yd, ydd;
};
Deflected deflected(int n) {
  Deflected d{Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (int i = 0; i < n; ++i) d.y[i] = 0.02 * std::cos(i + 0.3), d.yd[i] = 0.03 * std::sin(i), d.ydd[i] = 0.004 * i;
  return d;
}

}  // namespace

// Inflow::at with the states: sum_j a_j phi_j(r) t_j(psi), t_j by std::cos / std::sin of m psi, at
// points over the disk (the Chebyshev recurrence of the harmonics and the grouping by harmonic are
// the code's; this sum is the definition).
TEST(FiniteStateInflow, InflowOfTheStatesIsItsDefinition) {
  const aero::FiniteStateInflow m = synthetic_model();
  const double a[5] = {0.01, -0.02, 0.015, 0.007, -0.011};
  aero::Inflow in;
  in.lambda_free = 0.01, in.lambda_induced = 0.04, in.kx = 0.3, in.ky = -0.2;
  in.set_state_inflow(m.states, a);
  double worst = 0.0;
  for (double r : {0.1, 0.45, 0.8, 1.0})
    for (double psi : {0.0, 0.7, 2.2, 4.1, 5.9}) {
      double expected = 0.01 + 0.04 * (1 + 0.3 * r * std::cos(psi) - 0.2 * r * std::sin(psi));
      for (int j = 0; j < 5; ++j) {
        const auto& s = m.states[static_cast<size_t>(j)];
        expected += a[j] * aero::evaluate_polynomial(s.shape, r) *
                    (s.sine ? std::sin(s.harmonic * psi) : std::cos(s.harmonic * psi));
      }
      worst = std::max(worst, std::abs(in.at(r, std::cos(psi), std::sin(psi)) - expected));
    }
  EXPECT_LT(worst, 1e-16);
  // All states at rest: no state inflow at all (the same bits as without the states).
  const double zero[5] = {};
  in.set_state_inflow(m.states, zero);
  EXPECT_TRUE(in.state_cos.empty());
}

// The strip drive with the Pitt-Peters shapes, sum_p F_z (1, X_s, Y_s) with (X_s, Y_s) the strip's
// deformed position in the shaft plane, against the hub-loads drive (F_z, -M_Y, M_X): the two are the
// same sums except for the hub moment's w F_x, w F_y terms and the sections' own moments, so on a
// blade deflected in lag alone (w = 0, no precone) with the quasi-steady loads at rest rates they agree to
// the sections' moments. The thrust row is the same sum in both, to rounding.
TEST(FiniteStateInflow, StripDriveWithPittPetersShapesIsTheHubLoadsDrive) {
  test::Blade b = test::baseline();
  b.rotor.precone = 0.0;
  const BladeEquations eq = equations(b, aero::pitt_peters_labels());
  const aero::FiniteStateInflow hub = aero::pitt_peters_states(aero::pitt_peters({0.25, 0.03, 0.04}));
  aero::FiniteStateInflow strip = hub;
  strip.hub_loads_drive = false;
  const int n = eq.size();
  // Lag alone: the modal coordinates of the lag modes (no flap or torsion content).
  Eigen::VectorXd y = Eigen::VectorXd::Zero(n), z = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i)
    if (eq.mode_labels()[static_cast<size_t>(i)].rfind("LAG", 0) == 0) y[i] = 0.03;
  for (double psi : {0.4, 1.9, 3.3, 5.0}) {
    const Eigen::VectorXd th = eq.inflow_drive(y, z, z, psi, flight_with(b, hub));
    const Eigen::VectorXd ts = eq.inflow_drive(y, z, z, psi, flight_with(b, strip));
    EXPECT_NEAR(ts[0], th[0], 1e-15 * std::abs(th[0]));
    EXPECT_NEAR(ts[1], th[1], 5e-4 * th.tail(2).norm());  // measured: at most 1.5e-4
    EXPECT_NEAR(ts[2], th[2], 5e-4 * th.tail(2).norm());
  }
}

// d tau / d(y, y', y'') of the strip drive (the local pass with the position's share) against central
// differences of inflow_drive, and the whole inflow rows of A against central differences of the
// state rate, for the synthetic model of harmonics up to 3, on a blade with root offset and precone.
TEST(FiniteStateInflow, DriveJacobianIsItsCentralDifferences) {
  const test::Blade b = offset_preconed_blade();
  const aero::FiniteStateInflow m = synthetic_model();
  const BladeEquations eq = equations(b, labels(m));
  const FlightState f = flight_with(b, m);
  const int n = eq.size(), K = m.size();
  const Deflected d = deflected(n);
  Eigen::VectorXd x = eq.state(d.y, d.yd, Eigen::VectorXd::LinSpaced(K, 0.01, -0.01));
  const double psi = 1.3;
  const Eigen::MatrixXd A = eq.state_jacobian(x, psi, f);
  Eigen::MatrixXd Af(A.rows(), A.cols());
  for (int k = 0; k < x.size(); ++k) {
    const double h = 1e-6 * std::max(1.0, std::abs(x[k]));
    Eigen::VectorXd xp = x, xm = x;
    xp[k] += h, xm[k] -= h;
    Af.col(k) = (eq.state_rate(xp, psi, f) - eq.state_rate(xm, psi, f)) / (2 * h);
  }
  const Eigen::MatrixXd rows = A.middleRows(2 * n, K), rows_fd = Af.middleRows(2 * n, K);
  EXPECT_GT(rows.cwiseAbs().maxCoeff(), 1e-2);
  EXPECT_LT((rows - rows_fd).cwiseAbs().maxCoeff(), 1e-7 * rows.cwiseAbs().maxCoeff());
  EXPECT_LT((A - Af).cwiseAbs().maxCoeff(), 1e-7 * A.cwiseAbs().maxCoeff());
}

// The same inflow rows of A on STRUCT JACOBIAN FD (the drive's Jacobian by central differences of
// inflow_drive in (y, y', y'')) as by the local pass, for the synthetic model on the explicit path: two
// routes to one derivative, within the central differences' error.
TEST(FiniteStateInflow, DriveJacobianOfTheFiniteDifferencePathIsTheLocalPass) {
  const test::Blade b = offset_preconed_blade();
  const aero::FiniteStateInflow m = synthetic_model();
  const FlightState f = flight_with(b, m);
  model::StructuralOptions so;
  so.path = model::StructuralPath::Explicit;
  so.jacobian = model::JacobianMethod::FiniteDifference;
  AeroOptions ao;
  ao.inflow_states = labels(m);
  const BladeEquations fd(b.rotor, b.modes, b.basis, 8, so, ao), local = equations(b, labels(m));
  const int n = local.size(), K = m.size();
  const Deflected d = deflected(n);
  const Eigen::VectorXd x = local.state(d.y, d.yd, Eigen::VectorXd::LinSpaced(K, 0.01, -0.01));
  const Eigen::MatrixXd a = local.state_jacobian(x, 2.1, f).middleRows(2 * n, K);
  const Eigen::MatrixXd c = fd.state_jacobian(x, 2.1, f).middleRows(2 * n, K);
  EXPECT_LT((a - c).cwiseAbs().maxCoeff(), 1e-8 * a.cwiseAbs().maxCoeff());  // measured 3e-10
}

// Every extra-state block passes the zero-state check: the synthetic model's states and airfoil
// states at rest are the blade without them, to the last bit.
TEST(FiniteStateInflow, ZeroStatesAreTheBladeWithoutThem) {
  const test::Blade b = test::baseline();
  const aero::FiniteStateInflow m = synthetic_model();
  const BladeEquations with = equations(b, labels(m), 2), without = equations(b, {});
  test::expect_zero_extra_states_are_the_blade_without_them(with, without, flight_with(b, m), m.size() + 4);
  EXPECT_EQ(with.exponent_labels()[static_cast<size_t>(with.size())], "S0");
}

}  // namespace imra::solve
