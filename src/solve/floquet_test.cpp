#include "solve/floquet.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace imra::solve {

namespace {
constexpr double kPi = std::numbers::pi;

// Classical RK4 with a fixed step: an independent integrator for the checks.
Eigen::MatrixXd rk4_transition(const PeriodicMatrix& A, int n, int steps) {
  Eigen::MatrixXd X = Eigen::MatrixXd::Identity(n, n), M(n, n);
  const double h = 2 * kPi / steps;
  auto f = [&](double t, const Eigen::MatrixXd& Y) {
    A(t, M);
    return Eigen::MatrixXd(M * Y);
  };
  for (int s = 0; s < steps; ++s) {
    const double t = s * h;
    const Eigen::MatrixXd k1 = f(t, X), k2 = f(t + h / 2, X + h / 2 * k1), k3 = f(t + h / 2, X + h / 2 * k2),
                          k4 = f(t + h, X + h * k3);
    X += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return X;
}

// Rigid flapping blade (no hinge offset, uniform inflow, no reverse flow):
//   beta'' + (gamma/8)(1 + 4/3 mu sin psi) beta' + [nu^2 + (gamma/8)(4/3 mu cos psi + mu^2 sin 2psi)] beta = 0
// (the classical equation of Peters and Hohenemser, JAHS 16(2), 1971), as a first-order system.
PeriodicMatrix flapping(double gamma, double nu, double mu) {
  return [=](double psi, Eigen::MatrixXd& A) {
    A.resize(2, 2);
    const double c = gamma / 8.0 * (1.0 + 4.0 / 3.0 * mu * std::sin(psi));
    const double k = nu * nu + gamma / 8.0 * (4.0 / 3.0 * mu * std::cos(psi) + mu * mu * std::sin(2 * psi));
    A << 0.0, 1.0, -k, -c;
  };
}
}  // namespace

// Constant coefficients: the exponents are the eigenvalues of A (frequencies
// resolved with the eigenvalues' own imaginary parts as estimates).
TEST(Floquet, ConstantSystemExponentsAreEigenvalues) {
  std::mt19937 rng(3);
  // damping of the order of rotor modes' (|Re eta| < 0.6/rev): a multiplier
  // e^(2 pi Re eta) far below the absolute tolerance would lose digits (doc/theory/floquet.md)
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  Eigen::MatrixXd A0(4, 4);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) A0(i, j) = u(rng);
  A0 -= 0.2 * Eigen::MatrixXd::Identity(4, 4);
  const auto T = transition_matrix([&](double, Eigen::MatrixXd& A) { A = A0; }, 4);
  const Eigen::VectorXcd ev = A0.eigenvalues();
  const auto ex = characteristic_exponents(T.phi);
  for (Eigen::Index k = 0; k < ev.size(); ++k) {
    double best = 1e9;
    for (const auto& e : ex) {
      const double im = resolve_frequency(e.exponent.imag(), ev[k].imag());
      best = std::min(best, std::abs(std::complex<double>(e.exponent.real(), im) - ev[k]));
    }
    EXPECT_LT(best, 1e-8) << ev[k];
  }
}

// Hover: eta = -gamma/16 +- i sqrt(nu^2 - (gamma/16)^2).
TEST(Floquet, RigidFlapInHover) {
  const double gamma = 8.0, nu = 1.0;
  const auto ex = characteristic_exponents(transition_matrix(flapping(gamma, nu, 0.0), 2).phi);
  const double re = -gamma / 16, im = std::sqrt(nu * nu - re * re);
  // ln gives the frequency modulo 1/rev (0.866 appears as -0.134): resolve it
  // against the two candidate branches and keep the nearer
  for (const auto& e : ex) {
    EXPECT_NEAR(e.exponent.real(), re, 1e-9);
    const double a = resolve_frequency(e.exponent.imag(), im), b = resolve_frequency(e.exponent.imag(), -im);
    EXPECT_NEAR(std::min(std::abs(a - im), std::abs(b + im)), 0.0, 1e-9);
  }
  EXPECT_NEAR(ex[0].exponent.imag() + ex[1].exponent.imag(), 0.0, 1e-12);  // a conjugate pair
}

// Forward flight: CVODE's transition matrix equals an independent RK4 one, and
// Liouville's formula det Phi(T) = exp(int_0^T tr A) fixes the sum of the real
// parts: Re(eta_1) + Re(eta_2) = -gamma/8 for every advance ratio.
TEST(Floquet, RigidFlapInForwardFlight) {
  for (double mu : {0.2, 0.5, 1.0}) {
    const auto sys = flapping(6.0, 1.1, mu);
    const auto T = transition_matrix(sys, 2);
    EXPECT_LT((T.phi - rk4_transition(sys, 2, 4000)).norm(), 1e-9) << mu;
    const auto ex = characteristic_exponents(T.phi);
    EXPECT_NEAR(ex[0].exponent.real() + ex[1].exponent.real(), -6.0 / 8.0, 1e-9) << mu;
    EXPECT_NEAR(T.phi.determinant(), std::exp(-6.0 / 8.0 * 2 * kPi), 1e-10) << mu;
  }
}

// Hover-like constant modal system y'' + 2 zeta_k w_k y' + w_k^2 y = 0 with the
// baseline's six rotating frequencies (several above 1/rev, so ln's integer
// ambiguity matters): every exponent is identified with its own mode and equals
// -zeta w +- i w sqrt(1 - zeta^2).
TEST(Floquet, ModeIdentificationResolvesFrequencies) {
  const std::vector<double> w{0.73, 1.12, 3.17, 3.3615, 4.4720, 7.4571};
  const std::vector<double> zeta{0.02, 0.05, 0.01, 0.03, 0.02, 0.04};
  const int n = static_cast<int>(w.size());
  auto sys = [&](double, Eigen::MatrixXd& A) {
    A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    for (int k = 0; k < n; ++k) {
      A(k, n + k) = 1.0;
      A(n + k, k) = -w[k] * w[k];
      A(n + k, n + k) = -2 * zeta[k] * w[k];
    }
  };
  const auto ids = identify_modes(characteristic_exponents(transition_matrix(sys, 2 * n).phi), w);
  ASSERT_EQ(ids.size(), 2u * n);
  std::vector<int> count(n, 0);
  for (const auto& id : ids) {
    const int k = id.mode;
    ++count[k];
    EXPECT_GT(id.participation[k], 0.999);
    EXPECT_NEAR(id.damping, -zeta[k] * w[k], 1e-8) << k;
    EXPECT_NEAR(std::abs(id.frequency), w[k] * std::sqrt(1 - zeta[k] * zeta[k]), 1e-8) << k;
  }
  for (int k = 0; k < n; ++k) EXPECT_EQ(count[k], 2) << "mode " << k << " gets a conjugate pair";
}

// A multiplier that is exactly zero (a state decaying by exp(-1000) or more in a revolution, as the
// Magnus exponential returns it) has a finite exponent at the round-off floor eps max |Phi|, and the
// resolved ones are untouched.
TEST(Floquet, UnresolvedMultiplierHasTheRoundOffFloor) {
  Eigen::MatrixXd phi = Eigen::MatrixXd::Zero(3, 3);
  phi(0, 0) = 0.5, phi(1, 1) = 0.0, phi(2, 2) = -0.25;
  const std::vector<CharacteristicExponent> e = characteristic_exponents(phi);
  ASSERT_EQ(e.size(), 3u);
  const double T = 2 * std::numbers::pi;
  EXPECT_NEAR(e[0].exponent.real(), std::log(0.5) / T, 1e-15);
  EXPECT_NEAR(e[1].exponent.real(), std::log(0.25) / T, 1e-15);
  EXPECT_NEAR(e[1].exponent.imag(), 0.5, 1e-15);  // a negative multiplier: half a cycle per rev
  EXPECT_TRUE(std::isfinite(e[2].exponent.real()));
  EXPECT_NEAR(e[2].exponent.real(), std::log(std::numeric_limits<double>::epsilon() * 0.5) / T, 1e-12);
  EXPECT_EQ(e[2].multiplier, std::complex<double>(0.0));
}

TEST(Floquet, ResolveFrequency) {
  EXPECT_NEAR(resolve_frequency(0.27, 1.3), 1.27, 1e-15);
  EXPECT_NEAR(resolve_frequency(-0.27, -1.2), -1.27, 1e-15);
  EXPECT_NEAR(resolve_frequency(0.4, 0.0), 0.4, 1e-15);
}

}  // namespace imra::solve
