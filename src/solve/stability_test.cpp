// Mode identification of the characteristic exponents and its continuation along a sweep.
#include "solve/stability.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>

#include "fem/rotating_modes.hpp"
#include "model/uniform_rotor.hpp"

namespace imra::solve {
namespace {

IdentifiedExponent exponent(double re, double freq, std::vector<double> participation) {
  IdentifiedExponent e;
  e.damping = re;
  e.frequency = freq;
  e.exponent.exponent = {re, freq - std::floor(freq)};
  e.exponent.multiplier = {0.5, 0.5};  // a complex pair's (not real)
  e.participation = std::move(participation);
  e.mode = e.participation[0] >= e.participation[1] ? 0 : 1;
  return e;
}

ModeExponent row(const std::string& mode, double re, double freq, double participation) {
  ModeExponent m;
  m.mode = mode;
  m.label = mode;
  m.real = re;
  m.frequency = freq;
  m.participation = participation;
  m.found = true;
  return m;
}

TEST(ModeExponents, ByParticipationThenByContinuation) {
  // Two modes near a coalescence: the participations have swapped (each exponent
  // is 60 % the other mode), but the exponents have moved little since the last point.
  std::vector<IdentifiedExponent> all = {exponent(-0.10, 1.00, {0.4, 0.6}), exponent(-0.20, 1.10, {0.6, 0.4})};
  const std::vector<std::string> labels = {"LAG2", "FLAP2"};
  const auto by_participation = mode_exponents(all, labels);
  EXPECT_DOUBLE_EQ(by_participation[0].real, -0.20);
  EXPECT_DOUBLE_EQ(by_participation[1].real, -0.10);
  EXPECT_DOUBLE_EQ(by_participation[0].participation, 0.6);

  std::vector<ModeExponent> previous(2);
  previous[0] = row("LAG2", -0.101, 0.99, 0.9);
  previous[1] = row("FLAP2", -0.199, 1.11, 0.9);
  const auto tracked = mode_exponents(all, labels, &previous);
  EXPECT_DOUBLE_EQ(tracked[0].real, -0.10);
  EXPECT_DOUBLE_EQ(tracked[0].frequency, 1.00);
  EXPECT_DOUBLE_EQ(tracked[1].real, -0.20);
  EXPECT_TRUE(tracked[0].found && tracked[1].found);
  // damping ratio -Re / |eta|
  EXPECT_NEAR(tracked[0].damping_ratio, 0.10 / std::hypot(0.10, 1.00), 1e-15);
}


IdentifiedExponent real_exponent(double re, double freq, double multiplier_sign, std::vector<double> participation) {
  IdentifiedExponent e = exponent(re, freq, std::move(participation));
  e.exponent.multiplier = {multiplier_sign * std::exp(2 * M_PI * re), 0.0};
  e.exponent.exponent = {re, multiplier_sign < 0 ? 0.5 : 0.0};
  return e;
}

TEST(ModeExponents, RealPairKeepsBothMembers) {
  // A flap mode past the merge point: two real exponents (negative multipliers, frequency
  // locked at 1/2), both mostly FLAP1; the lower one has the larger participation, yet the
  // row shows the upper member (it decides stability) with the lower beside it.
  std::vector<IdentifiedExponent> all = {real_exponent(-0.30, 0.5, -1, {0.2, 0.8}),
                                         real_exponent(-0.70, 0.5, -1, {0.1, 0.9}),
                                         exponent(-0.05, 0.70, {0.99, 0.01}), exponent(-0.05, -0.70, {0.99, 0.01})};
  all[0].mode = all[1].mode = 1;
  const auto rows = mode_exponents(all, {"LAG1", "FLAP1"});
  ASSERT_TRUE(rows[1].found);
  EXPECT_TRUE(rows[1].real_pair);
  EXPECT_DOUBLE_EQ(rows[1].real, -0.30);
  EXPECT_DOUBLE_EQ(rows[1].lower_real, -0.70);
  EXPECT_EQ(rows[1].index, 0);
  EXPECT_EQ(rows[1].lower_index, 1);
  EXPECT_DOUBLE_EQ(rows[1].frequency, 0.5);
  EXPECT_STREQ(rows[1].member(), "real pair, upper");
  // the complex row takes the upper member of its pair
  EXPECT_DOUBLE_EQ(rows[0].frequency, 0.70);
  EXPECT_STREQ(rows[0].member(), "complex, upper");
  EXPECT_EQ(rows[0].label, "LAG1");
}

TEST(ModeExponents, MixedExponentIsLabelledMixed) {
  // The TORS1 row gets an exponent that is 95 % FLAP2 (a close frequency): it is shown as
  // mixed, with both names and shares; continued from a labelled row it keeps its label.
  std::vector<IdentifiedExponent> all = {exponent(-0.02, 3.30, {0.97, 0.03}), exponent(-0.01, 3.25, {0.95, 0.05})};
  const std::vector<std::string> labels = {"FLAP2", "TORS1"};
  const auto rows = mode_exponents(all, labels);
  EXPECT_EQ(rows[0].label, "FLAP2");
  EXPECT_EQ(rows[1].label, "mixed FLAP2 95% / TORS1 5%");
  const ExponentLabel l = label_exponent({0.45, 0.40, 0.15}, {"A", "B", "C"});
  EXPECT_FALSE(l.supported);
  EXPECT_EQ(l.text, "mixed A 45% / B 40%");
  EXPECT_TRUE(label_exponent({0.5, 0.5}, {"A", "B"}).supported);
  std::vector<ModeExponent> previous(2);
  previous[0] = row("FLAP2", -0.02, 3.30, 0.97);
  previous[1] = row("TORS1", -0.01, 3.25, 0.60);
  const auto continued = mode_exponents(all, labels, &previous);
  EXPECT_TRUE(continued[1].continued);
  EXPECT_EQ(continued[1].label, "TORS1");
}

TEST(ExponentLabels, LockedFrequencyOfARealExponent) {
  // Lambda < 0: 1/2 + k; Lambda > 0: k; the k/2 nearest the estimate, never negative.
  CharacteristicExponent c;
  c.multiplier = {-0.3, 0.0};
  EXPECT_DOUBLE_EQ(locked_frequency(c, 0.87), 0.5);
  EXPECT_DOUBLE_EQ(locked_frequency(c, 1.3), 1.5);
  EXPECT_DOUBLE_EQ(locked_frequency(c, -2.0), 0.5);
  c.multiplier = {0.2, 0.0};
  EXPECT_DOUBLE_EQ(locked_frequency(c, 1.1), 1.0);
  EXPECT_DOUBLE_EQ(locked_frequency(c, 0.3), 0.0);
}

TEST(ExponentLabels, BothMembersOfAComplexPairWithOppositeFrequencies) {
  // A constant modal system: the eigenvalues of A are the exponents; Phi = exp(2 pi A).
  const int n = 2;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  A.topRightCorner(n, n).setIdentity();
  A(2, 0) = -(0.73 * 0.73 + 0.01 * 0.01), A(2, 2) = -0.02;  // -0.01 +- 0.73 i
  A(3, 1) = -(3.7 * 3.7 + 0.04 * 0.04), A(3, 3) = -0.08;    // -0.04 +- 3.7 i
  Eigen::EigenSolver<Eigen::MatrixXd> es(A * 2 * M_PI);
  const Eigen::MatrixXcd V = es.eigenvectors();
  const Eigen::MatrixXcd L = es.eigenvalues().array().exp().matrix().asDiagonal();
  const Eigen::MatrixXd phi = (V * L * V.inverse()).real();
  // Phi sampled over the period, exp(A psi_k), gives the harmonics that resolve the frequencies.
  std::vector<Eigen::MatrixXd> samples;
  for (int k = 0; k < 36; ++k) {
    const Eigen::MatrixXcd Lk = (es.eigenvalues() * (k / 36.0)).array().exp().matrix().asDiagonal();
    samples.push_back((V * Lk * V.inverse()).real());
  }
  const auto ids = identify_all_exponents(characteristic_exponents(phi), samples, {0.73, 3.7});
  ASSERT_EQ(ids.size(), 4u);
  std::vector<double> f;
  for (const auto& e : ids) f.push_back(e.frequency);
  std::sort(f.begin(), f.end());
  EXPECT_NEAR(f[0], -3.7, 1e-9);
  EXPECT_NEAR(f[1], -0.73, 1e-9);
  EXPECT_NEAR(f[2], 0.73, 1e-9);
  EXPECT_NEAR(f[3], 3.7, 1e-9);
}

// The baseline blade (km2 only, as its deck) or a coupled one, in vacuum about the undeformed
// state at the modes' pitch: the blade equations and the Floquet exponents of their A(psi).
struct VacuumPoint {
  std::unique_ptr<BladeEquations> eq;
  StabilityResult s;
};
VacuumPoint vacuum_point(double km1, double km2, double tip_twist) {
  model::RotorModel r = model::baseline_rotor(tip_twist);
  auto st = r.blade.stations();
  for (auto& x : st) x.p.km1 = km1, x.p.km2 = km2;
  r.blade = model::BladeProperties(st);
  const fem::ModalSolution modes = fem::rotating_modes(r, 10, 0.0);
  model::ModeSelection sel;
  sel.n_lag = 3, sel.n_flap = 3, sel.n_torsion = 2;
  const std::vector<int> basis = fem::select_modal_basis(modes, sel);
  AeroOptions ao;
  ao.aerodynamics = false;
  model::StructuralOptions so;
  so.path = model::StructuralPath::Explicit;
  auto eq = std::make_unique<BladeEquations>(r, modes, basis, 10, so, ao);
  PeriodicResponse z;
  z.converged = true;
  for (int j = 0; j < 8; ++j) z.psi.push_back(2 * M_PI * j / 8);
  z.y = z.yd = z.ydd = Eigen::MatrixXd::Zero(eq->size(), 8);
  StabilityResult s = floquet_stability(*eq, FlightState{}, z);
  return {std::move(eq), std::move(s)};
}

TEST(FloquetStability, VacuumExponentsAreTheRotatingFrequencies) {
  // One inertia model (doc/theory/rotating-beam-element.md, doc/theory/inertia-operator.md):
  // in vacuum the Floquet exponents of the forward-flight equations are +-i omega_k of the
  // rotating modes. The baseline's section (km2 = 0.03 here, km1 = 0, no twist): the lag
  // modes carry the rotary inertia m km2^2 v'dot^2 (LAG2 would be 0.35 % off without it).
  const VacuumPoint v = vacuum_point(0.0, 0.03, 0.0);
  const int n = v.eq->size();
  ASSERT_EQ(static_cast<int>(v.s.modes.size()), n);
  for (int k = 0; k < n; ++k) {
    const ModeExponent& m = v.s.modes[static_cast<size_t>(k)];
    EXPECT_TRUE(m.found);
    EXPECT_NEAR(m.frequency, v.eq->mode_frequencies()[static_cast<size_t>(k)], 1e-6) << m.mode;
    EXPECT_NEAR(m.real, 0.0, 1e-8) << m.mode;
  }
}

TEST(FloquetStability, VacuumExponentsWithSectionGyroscopicCoupling) {
  // With km1 != 0 and twist the sections' own Coriolis (gyroscopic) coupling of flap and
  // torsion, which normal modes cannot carry, remains: the exponents are then the
  // eigenvalues of y'' + C y' + diag(omega^2) y = 0 with the gyroscopic C of the
  // linearization (M = I and K = diag(omega^2) exactly), not +-i omega_k.
  const VacuumPoint v = vacuum_point(0.01, 0.03, -0.14);
  const int n = v.eq->size();
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
  const BladeLinearization L = v.eq->linearize(z, z, z, 0.0, FlightState{});
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  A.topRightCorner(n, n).setIdentity();
  A.bottomLeftCorner(n, n) = -L.K;
  A.bottomRightCorner(n, n) = -L.C;
  Eigen::EigenSolver<Eigen::MatrixXd> es(A);
  double largest_shift = 0.0;
  for (int k = 0; k < n; ++k) {
    const ModeExponent& m = v.s.modes[static_cast<size_t>(k)];
    double best = 1e9;
    for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i)
      best = std::min(best, std::abs(std::complex<double>(m.real, m.frequency) - es.eigenvalues()[i]));
    EXPECT_LT(best, 1e-7) << m.mode;
    largest_shift = std::max(largest_shift, std::abs(m.frequency - v.eq->mode_frequencies()[static_cast<size_t>(k)]));
  }
  EXPECT_GT(L.C.norm(), 1e-4);
  EXPECT_GT(largest_shift, 1e-5);  // the coupling is there, and it is all the difference
}

}  // namespace
}  // namespace imra::solve

namespace imra::solve {
namespace {

TEST(ModeExponents, ContinuedRowKeepsItsFrequencyBranch) {
  // The rigid flapping blade at gamma = 12 from mu = 0.8 to 1.0 (validation case rigid_flap_gamma12):
  // the harmonic content favours 1.152/rev (Im eta = +0.152) at mu = 1.0, the branch continued from
  // hover is 0.848/rev, the other member's Im eta = -0.152 plus 1. The continued row takes that branch,
  // and its conjugate in `all` the opposite frequency.
  const std::complex<double> eta(-0.8437, 0.1523);
  IdentifiedExponent up, down;
  up.exponent.exponent = eta, up.exponent.multiplier = std::exp(2 * M_PI * eta);
  down.exponent.exponent = std::conj(eta), down.exponent.multiplier = std::conj(up.exponent.multiplier);
  up.damping = down.damping = eta.real();
  up.frequency = 1.1523, down.frequency = -1.1523;  // as the harmonic content resolves them
  up.participation = down.participation = {1.0};
  up.mode = down.mode = 0;
  std::vector<IdentifiedExponent> all = {up, down};
  const std::vector<ModeExponent> previous = {row("FLAP1", -0.7884, 0.8675, 1.0)};
  const auto rows = mode_exponents(all, {"FLAP1"}, &previous);
  ASSERT_TRUE(rows[0].found);
  EXPECT_TRUE(rows[0].continued);
  EXPECT_NEAR(rows[0].frequency, 1.0 - 0.1523, 1e-12);
  EXPECT_EQ(rows[0].index, 1);
  EXPECT_NEAR(all[1].frequency, 1.0 - 0.1523, 1e-12);
  EXPECT_NEAR(all[0].frequency, -(1.0 - 0.1523), 1e-12);
  // Without a previous point the harmonic content's branch stands.
  std::vector<IdentifiedExponent> fresh = {up, down};
  const auto first = mode_exponents(fresh, {"FLAP1"});
  EXPECT_NEAR(first[0].frequency, 1.1523, 1e-12);
}

}  // namespace
}  // namespace imra::solve
