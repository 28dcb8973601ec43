// The harmonic content of a Floquet mode (solve/floquet_modes.hpp, doc/theory/floquet.md): closed
// forms of Floquet solutions built harmonic by harmonic, and a constant system sampled exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include <unsupported/Eigen/MatrixFunctions>

#include "solve/exponent_labels.hpp"
#include "solve/floquet_modes.hpp"

namespace imra::solve {
namespace {

constexpr double kTwoPi = 6.283185307179586;

// Real samples Phi_k with Phi_k v = x(psi_k) for the (complex) solution x: only their action on v
// (and on its conjugate) matters to the content.
std::vector<Eigen::MatrixXd> samples_of(const std::function<Eigen::VectorXcd(double)>& x, int K) {
  const Eigen::VectorXcd v = x(0.0);
  Eigen::MatrixXd V(v.size(), 2);
  V << v.real(), v.imag();
  const Eigen::MatrixXd pinv = V.completeOrthogonalDecomposition().pseudoInverse();
  std::vector<Eigen::MatrixXd> out;
  for (int k = 0; k < K; ++k) {
    const Eigen::VectorXcd xk = x(kTwoPi * k / K);
    Eigen::MatrixXd X(v.size(), 2);
    X << xk.real(), xk.imag();
    out.push_back(X * pinv);
  }
  return out;
}

TEST(FloquetModeContent, TorsionExponentWithAFlapHarmonic) {
  // Two modes, flap 1.1/rev and torsion 3.3/rev; the exponent -0.1 + 3.3 i (principal value
  // -0.1 + 0.3 i) whose solution carries the flap mode at the shifted harmonic 1.3/rev with the same
  // amplitude: y_F = exp((eta + i) psi), y_T = exp((eta + 3 i) psi). The energies
  // E_j = |a_j|^2 (omega_j^2 + |eta + i h_j|^2): 1.21 + 1.70 = 2.91 (flap), 10.89 + 10.90 = 21.79 (torsion).
  const std::complex<double> eta(-0.1, 0.3), I(0.0, 1.0);
  auto x = [&](double psi) {
    Eigen::VectorXcd s(4);
    s << std::exp((eta + I) * psi), std::exp((eta + 3.0 * I) * psi), (eta + I) * std::exp((eta + I) * psi),
        (eta + 3.0 * I) * std::exp((eta + 3.0 * I) * psi);
    return s;
  };
  CharacteristicExponent c;
  c.exponent = eta;
  c.multiplier = std::exp(kTwoPi * eta);
  c.eigenvector = x(0.0);
  const FloquetModeContent m = floquet_mode_content(c, samples_of(x, 36), {1.1, 3.3}, 0);
  const double EF = 1.1 * 1.1 + std::norm(eta + I), ET = 3.3 * 3.3 + std::norm(eta + 3.0 * I);
  EXPECT_NEAR(m.participation[0], EF / (EF + ET), 1e-12);
  EXPECT_NEAR(m.participation[1], ET / (EF + ET), 1e-12);
  EXPECT_EQ(m.mode, 1);
  EXPECT_EQ(m.harmonic, 3);
  EXPECT_NEAR(m.frequency, 3.3, 1e-12);
  // The weights of earlier versions, |y|^2 + |ydot|^2 / |eta|^2 of v alone, gave the flap mode 37 %:
  // its velocity at 1.3/rev counted as if at the exponent's 3.3/rev, its stiffness as the torsion mode's.
  EXPECT_NEAR(modal_participation(c.eigenvector, 2, std::abs(std::complex<double>(-0.1, 3.3)))[0],
              (1.0 + std::norm(eta + I) / 10.9) / (3.0 + std::norm(eta + I) / 10.9), 1e-12);
  // The conjugate member: the same shares, the negative frequency.
  CharacteristicExponent d = c;
  d.exponent = std::conj(eta), d.multiplier = std::conj(c.multiplier), d.eigenvector = c.eigenvector.conjugate();
  const FloquetModeContent mc = floquet_mode_content(d, samples_of(x, 36), {1.1, 3.3}, 0);
  EXPECT_NEAR(mc.participation[1], m.participation[1], 1e-12);
  EXPECT_NEAR(mc.frequency, -3.3, 1e-12);
}

TEST(FloquetModeContent, RealMultiplierLockedAtTheFlapModesHalfInteger) {
  // Lambda < 0: eta = -0.78 + i/2. The real solution y_F = exp(-0.78 psi) cos(psi / 2) with a small
  // torsion part 1e-3 exp(-0.78 psi) cos(21.5 psi): the flap mode's harmonics are +-1/2/rev, so the
  // frequency is locked at 1/2, not at the torsion mode's 21.5.
  const double a = -0.78;
  auto x = [&](double psi) {
    const double e = std::exp(a * psi);
    Eigen::VectorXcd s(4);
    s << e * std::cos(0.5 * psi), 1e-3 * e * std::cos(21.5 * psi),
        e * (a * std::cos(0.5 * psi) - 0.5 * std::sin(0.5 * psi)),
        1e-3 * e * (a * std::cos(21.5 * psi) - 21.5 * std::sin(21.5 * psi));
    return s;
  };
  CharacteristicExponent c;
  c.multiplier = {-std::exp(kTwoPi * a), 0.0};
  c.exponent = std::log(c.multiplier) / kTwoPi;
  c.eigenvector = x(0.0);
  const std::vector<Eigen::MatrixXd> phi = samples_of(x, 72);
  const FloquetModeContent m = floquet_mode_content(c, phi, {0.87, 22.0}, 0);
  EXPECT_EQ(m.mode, 0);
  EXPECT_NEAR(m.frequency, 0.5, 1e-12);
  // Torsion's energy share: 1e-6 (22^2 + 0.78^2 + 21.5^2) against (0.87^2 + 0.78^2 + 0.5^2) of the flap mode.
  const double EF = 0.87 * 0.87 + a * a + 0.25, ET = 1e-6 * (22.0 * 22.0 + a * a + 21.5 * 21.5);
  EXPECT_NEAR(m.participation[1], ET / (EF + ET), 1e-12);
  const auto ids = identify_all_exponents({c}, phi, {0.87, 22.0});
  ASSERT_EQ(ids.size(), 1u);
  EXPECT_NEAR(ids[0].frequency, 0.5, 1e-12);
}

TEST(FloquetModeContent, ConstantSystemResolvedByItsHarmonics) {
  // A constant modal system sampled exactly, Phi(psi) = exp(A psi): the exponents' principal values
  // (Im mod 1) come back as the eigenvalues' frequencies, each with its own mode, with or without an
  // extra first-order state (a lag -2/rev coupled weakly to the rates).
  const int n = 2;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n + 1, 2 * n + 1);
  A.block(0, n, n, n).setIdentity();
  A(2, 0) = -(0.73 * 0.73 + 0.01 * 0.01), A(2, 2) = -0.02;  // -0.01 +- 0.73 i
  A(3, 1) = -(3.7 * 3.7 + 0.04 * 0.04), A(3, 3) = -0.08;    // -0.04 +- 3.7 i
  A(4, 4) = -2.0, A(4, 2) = 1e-3;
  const int K = 36;
  std::vector<Eigen::MatrixXd> phi;
  for (int k = 0; k < K; ++k) phi.push_back((A * (kTwoPi * k / K)).exp());
  const auto exps = characteristic_exponents((A * kTwoPi).exp());
  const auto ids = identify_all_exponents(exps, phi, {0.73, 3.7});
  ASSERT_EQ(ids.size(), 5u);
  Eigen::EigenSolver<Eigen::MatrixXd> es(A);
  for (const auto& id : ids) {
    // the eigenvalue of A with this damping
    Eigen::Index best = 0;
    for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i)
      if (std::abs(es.eigenvalues()[i].real() - id.damping) + std::abs(es.eigenvalues()[i].imag() - id.frequency) <
          std::abs(es.eigenvalues()[best].real() - id.damping) + std::abs(es.eigenvalues()[best].imag() - id.frequency))
        best = i;
    EXPECT_NEAR(id.frequency, es.eigenvalues()[best].imag(), 1e-9);
    EXPECT_GT(id.participation[static_cast<size_t>(id.mode)], 0.999);
    const int expected = std::abs(id.damping + 2.0) < 1e-6 ? 2 : std::abs(std::abs(id.frequency) - 0.73) < 1e-6 ? 0 : 1;
    EXPECT_EQ(id.mode, expected);
  }
}

}  // namespace
}  // namespace imra::solve
