// The constant-coefficient route of the stability analysis (solve/constant_coefficient.hpp,
// doc/theory/constant-coefficient-exponents.md): in hover the exponents from one
// eigenproblem of A equal the Floquet route's (the transition matrix by CVODE) to 1e-8,
// the route is chosen by itself, FLOQUET forces the transition matrix, and a condition
// that is not axisymmetric falls back to it with the reason.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "model/uniform_rotor.hpp"
#include "solve/constant_coefficient.hpp"
#include "solve/fourier.hpp"
#include "solve/harmonic_balance_trim.hpp"
#include "solve/quasilinearization.hpp"
#include "solve/stability.hpp"

namespace imra::solve {
namespace {

struct Hover {
  model::RotorModel rotor = model::baseline_rotor();
  fem::ModalSolution modes;
  std::vector<int> basis;
  Hover() {
    rotor.air_density = 5.5 / 3.0 / (2 * M_PI * 0.055);  // Lock number 5.5
    modes = fem::rotating_modes(rotor, 8, 0.0);
    basis = fem::select_modal_basis(modes, {});
  }
  BladeEquations equations() const {
    model::StructuralOptions so;
    so.path = model::StructuralPath::Explicit;
    so.jacobian = model::JacobianMethod::Analytic;
    return BladeEquations(rotor, modes, basis, 8, so, {});
  }
};

FlightState hover_state() {
  FlightState f;
  f.controls.theta0 = 0.14;
  f.stream.inflow.lambda_induced = 0.04;
  return f;
}

// The periodic response by quasilinearization from the harmonic-balance trim's.
PeriodicResponse response(const BladeEquations& eq, const FlightState& f) {
  HarmonicBalanceOptions o;
  o.harmonics = 2;
  const TrimResult t = trim_harmonic_balance(eq, TrimProblem(f), o);
  EXPECT_TRUE(t.converged) << t.message;
  QuasilinearizationOptions q;
  q.azimuths = 24;
  q.tolerance = 1e-10;
  const PeriodicResponse r = quasilinearization(eq, f, resample(t.response, 24), q);
  EXPECT_TRUE(r.converged);
  return r;
}

}  // namespace

TEST(ConstantCoefficient, HoverExponentsEqualTheFloquetRoute) {
  const Hover h;
  const BladeEquations eq = h.equations();
  const FlightState f = hover_state();
  ASSERT_EQ(axisymmetry_violation(f), "");
  const PeriodicResponse r = response(eq, f);

  // A is constant: at the check azimuths about the steady response, and at the response's
  // own 24 azimuths (where the state differs by the solver's tolerance only).
  const ConstantSystem c = constant_state_matrix(eq, f, r);
  EXPECT_TRUE(c.constant) << c.reason;
  EXPECT_LE(c.variation, kConstantTolerance);
  for (const Eigen::MatrixXd& A : state_matrices(eq, f, r))
    EXPECT_LT((A - c.A).cwiseAbs().maxCoeff(), 1e-8 * c.A.cwiseAbs().maxCoeff());

  const StabilityResult eig = floquet_stability(eq, f, r);  // AUTO
  StabilityOptions fo;
  fo.route = StabilityRoute::Floquet;
  fo.relative_tolerance = 1e-12;
  const StabilityResult flq = floquet_stability(eq, f, r, fo);
  EXPECT_TRUE(eig.eigen_route()) << eig.route_note;
  EXPECT_EQ(eig.steps, 0);
  EXPECT_FALSE(flq.eigen_route());
  EXPECT_GT(flq.steps, 0);

  // Every exponent (both members of each pair), resolved by the same identification:
  // damping and resolved frequency agree to 1e-8 per rev.
  ASSERT_EQ(eig.all.size(), flq.all.size());
  for (const IdentifiedExponent& e : eig.all) {
    double best = 1e9;
    for (const IdentifiedExponent& g : flq.all)
      best = std::min(best, std::abs(std::complex<double>(e.damping - g.damping, e.frequency - g.frequency)));
    EXPECT_LT(best, 1e-8) << e.damping << " " << e.frequency;
  }
  // The rows of the table: the same mode, exponent and label on both routes.
  ASSERT_EQ(eig.modes.size(), flq.modes.size());
  for (size_t m = 0; m < eig.modes.size(); ++m) {
    ASSERT_TRUE(eig.modes[m].found && flq.modes[m].found) << eig.modes[m].mode;
    EXPECT_NEAR(eig.modes[m].real, flq.modes[m].real, 1e-8) << eig.modes[m].mode;
    EXPECT_NEAR(eig.modes[m].frequency, flq.modes[m].frequency, 1e-8) << eig.modes[m].mode;
    EXPECT_EQ(eig.modes[m].label, flq.modes[m].label);
  }
  // And the eigenvalues of A themselves (a frequency above 1/rev is not folded).
  const Eigen::VectorXcd ev = Eigen::EigenSolver<Eigen::MatrixXd>(c.A).eigenvalues();
  for (const ModeExponent& m : eig.modes) {
    double best = 1e9;
    for (Eigen::Index i = 0; i < ev.size(); ++i)
      best = std::min(best, std::abs(std::complex<double>(m.real, m.frequency) - ev[i]));
    EXPECT_LT(best, 1e-12) << m.mode;
  }
}

TEST(ConstantCoefficient, NotAxisymmetricFallsBackToFloquet) {
  const Hover h;
  const BladeEquations eq = h.equations();
  // Cyclic pitch in hover: the condition says why, and A does vary with the azimuth.
  FlightState f = hover_state();
  f.controls.theta1c = 0.02;
  EXPECT_NE(axisymmetry_violation(f).find("cyclic pitch"), std::string::npos);
  const PeriodicResponse r = response(eq, f);
  const ConstantSystem c = constant_state_matrix(eq, f, r);
  EXPECT_FALSE(c.constant);
  EXPECT_GT(c.variation, 1e-6);
  StabilityOptions o;
  o.relative_tolerance = 1e-9;
  const StabilityResult s = floquet_stability(eq, f, r, o);
  EXPECT_FALSE(s.eigen_route());
  EXPECT_NE(s.route_note.find("not axisymmetric: cyclic pitch"), std::string::npos) << s.route_note;
  EXPECT_GT(s.steps, 0);
  // Forward flight and a first-harmonic inflow are named too.
  FlightState g = hover_state();
  g.stream.mu_x = 0.1;
  EXPECT_NE(axisymmetry_violation(g).find("in-plane free stream"), std::string::npos);
  FlightState k = hover_state();
  k.stream.inflow.kx = 0.3;
  EXPECT_NE(axisymmetry_violation(k).find("first-harmonic inflow"), std::string::npos);
}

TEST(ConstantCoefficient, ExponentsInTheFloquetForm) {
  // eta = -0.1 + 2.3 i: the multiplier e^(2 pi eta) and the exponent with Im folded to 0.3.
  Eigen::MatrixXd A(2, 2);
  A << -0.1, 2.3, -2.3, -0.1;
  const auto e = constant_system_exponents(A);
  ASSERT_EQ(e.size(), 2u);
  for (const auto& c : e) {
    EXPECT_NEAR(c.exponent.real(), -0.1, 1e-14);
    EXPECT_NEAR(std::abs(c.exponent.imag()), 0.3, 1e-12);
    const std::complex<double> ln = std::log(c.multiplier) / (2 * M_PI);
    EXPECT_NEAR(std::abs(ln - c.exponent), 0.0, 1e-12);
  }
}

}  // namespace imra::solve
