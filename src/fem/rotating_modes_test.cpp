#include "fem/rotating_modes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fem/centrifugal_tension.hpp"
#include "model/uniform_rotor.hpp"

namespace imra::fem {

namespace {
model::RotorModel uniform_blade(double ei_flap, double ei_lag, double gj, double km2 = 0.025) {
  model::SectionProperties p;
  p.ei_flap = ei_flap;
  p.ei_lag = ei_lag;
  p.gj = gj;
  p.km2 = km2;
  p.chord = 0.055;
  return model::uniform_rotor(p);
}

// Root of f in [a, b] by bisection (an independent solver for frequency equations).
template <class F>
double bisect(F f, double a, double b) {
  double fa = f(a);
  for (int i = 0; i < 200; ++i) {
    double m = 0.5 * (a + b), fm = f(m);
    if ((fm < 0) == (fa < 0)) a = m, fa = fm;
    else b = m;
  }
  return 0.5 * (a + b);
}
}  // namespace

// T(x) = int_x^1 m s ds + M_tip: for a uniform blade (1 - x^2)/2 + M.
TEST(CentrifugalTension, UniformBladeWithTipMass) {
  model::RotorModel r = uniform_blade(1, 1, 1);
  r.masses.push_back({1.0, 0.2, 0.0});
  CentrifugalTension T(r);
  for (double x : {0.0, 0.3, 0.77, 1.0}) EXPECT_NEAR(T(x), 0.5 * (1 - x * x) + 0.2, 1e-14) << x;
}

// Linearly tapered mass m = 2 - x: T(x) = int_x^1 (2 - s) s ds.
TEST(CentrifugalTension, TaperedBlade) {
  model::RotorModel r = uniform_blade(1, 1, 1);
  model::SectionProperties a = r.blade.at(0), b = a;
  a.mass = 2.0;
  b.mass = 1.0;
  model::SectionProperties mid = a;
  mid.mass = 1.5;
  r.blade = model::BladeProperties({{0.0, a}, {0.5, mid}, {1.0, b}});
  CentrifugalTension T(r);
  auto exact = [](double x) { return (1.0 - x * x) - (1.0 - x * x * x) / 3.0; };
  for (double x : {0.0, 0.25, 0.5, 0.9}) EXPECT_NEAR(T(x), exact(x), 1e-14) << x;
}

// Non-rotating: a uniform blade's frequencies do not depend on pitch (the
// principal axes just turn), and the flap mode moves along the pitched normal
// to the chord, so its lag kinetic-energy fraction is sin^2(theta).
TEST(RotatingModes, PitchTurnsThePrincipalAxes) {
  // Equal mass radii (km1 = km2): the sections' rotary inertia in bending is isotropic,
  // m km^2 (v'dot^2 + w'dot^2), so the kinetic fractions (which leave out the lag-flap
  // cross terms of an anisotropic section) are those of the translation alone.
  model::RotorModel r = uniform_blade(0.01, 0.09, 0.002);
  auto st = r.blade.stations();
  for (auto& x : st) x.p.km1 = x.p.km2;
  r.blade = model::BladeProperties(st);
  const double theta = 30.0 * std::numbers::pi / 180.0;
  const ModalSolution a = rotating_modes(r, 12, 0.0, 0.0);
  const ModalSolution b = rotating_modes(r, 12, theta, 0.0);
  for (size_t i = 0; i < 6; ++i) EXPECT_NEAR(b.modes[i].frequency, a.modes[i].frequency, 1e-9 * a.modes[i].frequency);
  const Mode* flap = find_mode(b, "FLAP1");
  ASSERT_NE(flap, nullptr);
  EXPECT_NEAR(flap->kinetic_fractions[0], std::pow(std::sin(theta), 2), 1e-9);
  EXPECT_NEAR(flap->kinetic_fractions[1], std::pow(std::cos(theta), 2), 1e-9);
}

// A cantilever with a tip mass M (ratio mu = M / (m L)): the frequency equation
// 1 + cos b cosh b + mu b (cos b sinh b - sin b cosh b) = 0, solved by bisection.
TEST(RotatingModes, TipMassAgainstFrequencyEquation) {
  model::RotorModel r = uniform_blade(1.0, 4.0, 1.0);
  const double mu = 0.5;
  r.masses.push_back({1.0, mu, 0.0});
  const ModalSolution s = rotating_modes(r, 24, 0.0, 0.0);
  auto eq = [mu](double b) {
    return 1 + std::cos(b) * std::cosh(b) + mu * b * (std::cos(b) * std::sinh(b) - std::sin(b) * std::cosh(b));
  };
  const double b1 = bisect(eq, 0.5, 2.5), b2 = bisect(eq, 3.0, 5.5);
  EXPECT_NEAR(find_mode(s, "FLAP1")->frequency, b1 * b1, 1e-7 * b1 * b1);
  EXPECT_NEAR(find_mode(s, "FLAP2")->frequency, b2 * b2, 1e-6 * b2 * b2);
}

// Modes have unit generalised mass and are M-orthogonal; they are sorted.
TEST(RotatingModes, NormalisationAndOrder) {
  const model::RotorModel r = uniform_blade(0.01, 0.03, 0.0023);
  const ModalSolution s = rotating_modes(r, 10, 0.2);
  const Eigen::MatrixXd phi = modal_matrix(s, {0, 1, 2, 3, 4});
  Eigen::MatrixXd red(static_cast<Eigen::Index>(s.matrices.free_dofs.size()), 5);
  for (size_t i = 0; i < s.matrices.free_dofs.size(); ++i) red.row(static_cast<Eigen::Index>(i)) = phi.row(s.matrices.free_dofs[i]);
  const Eigen::MatrixXd gm = red.transpose() * s.matrices.mass * red;
  EXPECT_LT((gm - Eigen::MatrixXd::Identity(5, 5)).norm(), 1e-10);
  for (size_t i = 1; i < s.modes.size(); ++i) EXPECT_LE(s.modes[i - 1].frequency, s.modes[i].frequency);
}

// A c.g. offset couples flap and torsion: the coupled FLAP1 carries torsional
// kinetic energy and its frequency moves; with e_g = 0 it carries none.
TEST(RotatingModes, CentreOfMassOffsetCouplesFlapAndTorsion) {
  model::RotorModel r = uniform_blade(0.01, 0.03, 0.0023);
  const ModalSolution a = rotating_modes(r, 10, 0.0);
  EXPECT_LT(find_mode(a, "FLAP1")->kinetic_fractions[2], 1e-12);
  model::SectionProperties p = r.blade.at(0.5);
  p.eg = 0.01;
  r.blade = model::BladeProperties({{0.0, p}, {1.0, p}});
  const ModalSolution b = rotating_modes(r, 10, 0.0);
  EXPECT_GT(find_mode(b, "FLAP1")->kinetic_fractions[2], 1e-6);
  EXPECT_GT(std::abs(find_mode(b, "FLAP1")->frequency - find_mode(a, "FLAP1")->frequency), 1e-6);
  EXPECT_LT((b.matrices.mass - b.matrices.mass.transpose()).norm(), 1e-14);
  EXPECT_LT((b.matrices.rotational - b.matrices.rotational.transpose()).norm(), 1e-14);
}

TEST(RotatingModes, BasisNeedsEnoughModesOfEachKind) {
  const model::RotorModel r = uniform_blade(0.01, 0.03, 0.0023);
  const ModalSolution s = rotating_modes(r, 1, 0.0);
  model::ModeSelection sel;
  sel.n_torsion = 3;  // one element has only two torsion dofs free
  EXPECT_THROW(select_modal_basis(s, sel), std::runtime_error);
  sel.n_torsion = 1;
  sel.n_lag = 1;
  sel.n_flap = 1;
  EXPECT_EQ(select_modal_basis(s, sel).size(), 3u);
}

}  // namespace imra::fem

namespace imra::fem {

// No torsional inertia (KM1 = KM2 = 0): the mass matrix is singular, and the failure is a
// reported eigenproblem failure naming the fields, not an internal error.
TEST(RotatingModes, SingularMassMatrixIsAReportedFailure) {
  const model::RotorModel r = uniform_blade(0.01, 0.03, 0.0023, 0.0);
  try {
    (void)rotating_modes(r, 6, 0.0);
    FAIL() << "no failure for a blade without torsional inertia";
  } catch (const EigenproblemFailure& e) {
    EXPECT_NE(std::string(e.what()).find("KM1, KM2"), std::string::npos) << e.what();
  }
}

// Stiffnesses twelve decades above the centrifugal stiffness: the modes cannot be solved
// in double precision, and the residual check says so; the baseline blade passes it.
TEST(RotatingModes, ResidualCheckCatchesABadlyConditionedProblem) {
  EXPECT_NO_THROW((void)rotating_modes(model::baseline_rotor(), 10, 0.0));
  // EIFLAP = 1e4 (the deck's upper limit) still solves; 1e6 does not (residual about 4e-4).
  EXPECT_NO_THROW((void)rotating_modes(uniform_blade(1e4, 0.03, 0.0023), 10, 0.0));
  try {
    (void)rotating_modes(uniform_blade(1e6, 0.03, 0.0023), 10, 0.0);
    FAIL() << "no failure at EIFLAP = 1e6";
  } catch (const EigenproblemFailure& e) {
    EXPECT_NE(std::string(e.what()).find("mode 1  omega^2 = "), std::string::npos) << e.what();
  }
}

}  // namespace imra::fem
