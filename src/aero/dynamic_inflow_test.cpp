#include "aero/dynamic_inflow.hpp"

#include <gtest/gtest.h>

#include <complex>

#include <cmath>
#include <numbers>

#include "aero/inflow.hpp"

namespace imra::aero {

constexpr double pi = std::numbers::pi;

// Lbar(chi) against the closed forms of Peters & HaQuang (1988) evaluated by hand
// (doc/theory/dynamic-inflow.md): hover diag(1/2, 2, 2); chi = 60 deg: cos = 1/2, tan 30 deg = 1/sqrt 3,
// Lbar_11 = 4/3, Lbar_22 = 8/3, coupling 15 pi / (64 sqrt 3) = 0.42510922; edgewise chi = 90 deg:
// Lbar_11 = 0, Lbar_22 = 4, coupling 15 pi / 64 = 0.73631077.
TEST(PittPeters, GainMatrixClosedForms) {
  const Eigen::Matrix3d h = pitt_peters_gain_shape(0.0);
  EXPECT_NEAR((h - Eigen::Vector3d(0.5, 2.0, 2.0).asDiagonal().toDenseMatrix()).cwiseAbs().maxCoeff(), 0.0, 1e-15);
  const Eigen::Matrix3d s = pitt_peters_gain_shape(pi / 3);
  EXPECT_NEAR(s(0, 0), 0.5, 1e-15);
  EXPECT_NEAR(s(1, 1), 4.0 / 3.0, 1e-14);
  EXPECT_NEAR(s(2, 2), 8.0 / 3.0, 1e-14);
  EXPECT_NEAR(s(1, 0), 0.42510922, 1e-8);
  EXPECT_NEAR(s(0, 1), -0.42510922, 1e-8);
  EXPECT_EQ(s(0, 2), 0.0);
  EXPECT_EQ(s(1, 2), 0.0);
  const Eigen::Matrix3d e = pitt_peters_gain_shape(pi / 2);
  EXPECT_NEAR(e(1, 1), 0.0, 1e-15);
  EXPECT_NEAR(e(2, 2), 4.0, 1e-14);
  EXPECT_NEAR(e(1, 0), 0.73631077, 1e-8);
  const Eigen::Matrix3d M = pitt_peters_apparent_mass();
  EXPECT_NEAR(M(0, 0), 0.84882636, 1e-8);  // 8 / (3 pi)
  EXPECT_NEAR(M(1, 1), 0.11317685, 1e-8);  // 16 / (45 pi)
  EXPECT_NEAR(M(2, 2), 0.11317685, 1e-8);
}

// The flow parameters: hover V_T = lambda, V = 2 lambda (d(lambda_i^2) / d lambda_i); edgewise
// (lambda -> 0 against mu) V -> mu; the skew chi = atan(mu / lambda).
TEST(PittPeters, FlowParameters) {
  const DiskFlow hover{0.0, 0.05, 0.05};
  EXPECT_NEAR(total_flow(hover), 0.05, 1e-16);
  EXPECT_NEAR(mass_flow(hover), 0.10, 1e-16);
  EXPECT_EQ(wake_skew(hover), 0.0);
  const DiskFlow fast{0.4, 1e-6, 1e-6};
  EXPECT_NEAR(mass_flow(fast), 0.4, 1e-10);
  const DiskFlow ff{0.2, 0.03, 0.04};  // free-stream part -0.01
  EXPECT_NEAR(wake_skew(ff), std::atan(0.2 / 0.03), 1e-15);
  EXPECT_NEAR(mass_flow(ff), (0.04 + 0.03 * 0.07) / std::sqrt(0.04 + 0.0009), 1e-15);
  EXPECT_THROW(pitt_peters({0.0, 0.0, 0.0}), std::invalid_argument);
}

// Hover time constants (Pitt & Peters 1981): tau_0 = 4 / (3 pi V), tau_c = tau_s = 32 / (45 pi V).
TEST(PittPeters, HoverTimeConstants) {
  const double lambda = 0.05, V = 2 * lambda;
  const PittPeters p = pitt_peters({0.0, lambda, lambda});
  const auto e = p.exponents();
  // least damped first: the thrust state (tau_0 = 4.244 per rev / (2 pi) at V = 0.1), then the moments
  EXPECT_NEAR(e[0].real(), -3 * pi * V / 4, 1e-12);
  EXPECT_NEAR(e[1].real(), -45 * pi * V / 32, 1e-12);
  EXPECT_NEAR(e[2].real(), -45 * pi * V / 32, 1e-12);
  for (const auto& z : e) EXPECT_EQ(z.imag(), 0.0);
}

// The free inflow is stable at every skew (the lambda_0 - lambda_1c block of L M has a positive
// determinant in these signs: m0 m1 (Lbar_11 / 2 + k^2) > 0).
TEST(PittPeters, FreeInflowIsStableAtEverySkew) {
  for (double mu : {0.01, 0.1, 0.2, 0.3, 0.5})
    for (double lambda : {0.005, 0.03, 0.08}) {
      const PittPeters p = pitt_peters({mu, lambda, 0.5 * lambda});
      for (const auto& z : p.exponents()) EXPECT_LT(z.real(), 0.0) << mu << " " << lambda;
    }
}

// The steady model: in hover lambda_0 = sqrt(C_T / 2) (momentum theory); in forward flight with
// C_c = 0 its thrust row is Glauert's equation (the same number as aero::glauert_inflow) and the
// longitudinal gradient is lambda_1c = 15 pi / 64 tan(chi / 2) C_T / V_T, i.e. lambda_1c / lambda_0 =
// 15 pi / 32 tan(chi / 2), Pitt and Peters' first-harmonic inflow.
TEST(PittPeters, SteadyInflowIsMomentumTheory) {
  for (double ct : {0.002, 0.005, 0.01}) {
    const SteadyInflow s = steady_pitt_peters(0.0, 0.0, {ct, 0.0, 0.0});
    EXPECT_NEAR(s.lambda[0], std::sqrt(ct / 2), 1e-14);
    EXPECT_NEAR(s.lambda[1], 0.0, 1e-16);
    EXPECT_NEAR(s.lambda[2], 0.0, 1e-16);
  }
  for (double mu : {0.05, 0.15, 0.3})
    for (double alpha : {0.0, 0.05, -0.05}) {
      const double ct = 0.006, mz = mu * std::tan(alpha);
      const SteadyInflow s = steady_pitt_peters(mu, mz, {ct, 0.0, 0.0});
      const UniformInflow g = glauert_inflow(ct, mu, alpha);
      EXPECT_NEAR(s.lambda[0], g.lambda_i, 1e-13) << mu << " " << alpha;
      const DiskFlow f{mu, g.lambda, g.lambda_i};
      EXPECT_NEAR(s.lambda[1], 15 * pi / 64 * std::tan(0.5 * wake_skew(f)) * ct / total_flow(f), 1e-13);
      EXPECT_NEAR(s.lambda[1] / s.lambda[0], 15 * pi / 32 * std::tan(0.5 * wake_skew(f)), 1e-12);
      EXPECT_NEAR(s.lambda[2], 0.0, 1e-16);
    }
}

// The perturbation gain L = Lbar / V against the derivative of the steady model where the two
// must agree: d lambda_0 / d C_T = 1 / (2 V) (d(V_T lambda_0) / d lambda_0 = V), d lambda_0 / d C_s = 0,
// and the lateral row d lambda_1s / d(C_T, C_c, C_s) = (0, 0, 4 / ((1 + cos chi) V)), at C_c = C_s = 0,
// by central differences of steady_pitt_peters. (The C_c column is not the steady model's derivative:
// Peters and HaQuang take V for the perturbation of every column, doc/theory/dynamic-inflow.md.)
TEST(PittPeters, PerturbationGainIsTheSteadyModelsDerivative) {
  for (double mu : {0.0, 0.1, 0.3}) {
    const Eigen::Vector3d C(0.006, 0.0, 0.0);
    const double mz = -0.02 * mu;
    const SteadyInflow s = steady_pitt_peters(mu, mz, C);
    const PittPeters p = pitt_peters({mu, mz + s.lambda[0], s.lambda[0]});
    for (int k = 0; k < 3; ++k) {
      const double h = 1e-6;
      Eigen::Vector3d Cp = C, Cm = C;
      Cp[k] += h, Cm[k] -= h;
      const Eigen::Vector3d d = (steady_pitt_peters(mu, mz, Cp).lambda - steady_pitt_peters(mu, mz, Cm).lambda) / (2 * h);
      if (k != 1) {
        EXPECT_NEAR(d[0], p.L(0, k), 1e-7 * std::max(1.0, std::abs(p.L(0, k)))) << mu << " " << k;
      }
      EXPECT_NEAR(d[2], p.L(2, k), 1e-7 * std::max(1.0, std::abs(p.L(2, k)))) << mu << " " << k;
    }
    EXPECT_NEAR(p.L(0, 0), 0.5 / mass_flow(p.flow), 1e-14);
  }
}

// The trim's form of the steady model (DYNINF BASE PITT): at the lambda_0 of the full steady solve
// (steady_pitt_peters, Newton on all three rows) the thrust-row residual vanishes and the first
// harmonics from lambda_0 and the moments alone are the full solve's lambda_1c, lambda_1s, with
// moments of either sign, in hover and in forward flight (climb and descent through the disk).
TEST(PittPeters, TrimFormEqualsTheFullSteadySolve) {
  for (double mu : {0.0, 0.1, 0.35})
    for (double mz : {0.0, 0.02, -0.01})
      for (const Eigen::Vector3d& C : {Eigen::Vector3d(0.006, 0.0, 0.0), Eigen::Vector3d(0.006, 4e-4, -3e-4),
                                       Eigen::Vector3d(0.004, -5e-4, 6e-4)}) {
        const SteadyInflow s = steady_pitt_peters(mu, mz, C);
        const double l0 = s.lambda[0];
        EXPECT_NEAR(steady_pitt_peters_thrust_residual(mu, mz, l0, C[0], C[1]), 0.0, 1e-14) << mu << " " << mz;
        const Eigen::Vector2d h = steady_pitt_peters_harmonics(mu, mz, l0, C[1], C[2]);
        EXPECT_NEAR(h[0], s.lambda[1], 1e-13) << mu << " " << mz;
        EXPECT_NEAR(h[1], s.lambda[2], 1e-13) << mu << " " << mz;
      }
  // Hover, C_c = 0: the residual is Glauert's (aero::Inflow::glauert_residual), bit for bit up to round-off.
  EXPECT_NEAR(steady_pitt_peters_thrust_residual(0.0, 0.0, 0.05, 0.006, 0.0),
              Inflow::glauert_residual(0.006, 0.0, 0.0, 0.05, 0.05), 1e-16);
  EXPECT_THROW(steady_pitt_peters_harmonics(0.0, 0.0, 0.0, 0.0, 0.0), std::invalid_argument);
}

// The closure's weight of harmonic m (InflowStateEquations::harmonic_weight) against its definition:
// N blades of interblade group p, blade q's loads e^{2 pi i p q / N} times blade 0's, drive harmonic m of
// the fixed frame by sum_q e^{2 pi i p q / N} e^{-+ 2 pi i m q / N}, nonzero exactly when m = +-p (mod N)
// (summed numerically here); where it is nonzero the weight is k_T for the collective group and k_M
// for the others. For N = 2..5, every group the closures use (0, 1, N/2) and m = 0..2N.
TEST(InflowClosure, HarmonicWeightIsTheGroupsFourierSum) {
  for (int N = 2; N <= 5; ++N)
    for (int p : {0, 1, N / 2}) {
      if (p == N / 2 && N % 2 != 0) continue;
      InflowStateEquations q;
      q.thrust_weight = 3.0, q.moment_weight = 7.0, q.group = p, q.blades = N;
      for (int m = 0; m <= 2 * N; ++m) {
        std::complex<double> plus = 0.0, minus = 0.0;
        for (int k = 0; k < N; ++k) {
          plus += std::polar(1.0, 2 * M_PI * (p + m) * k / N);
          minus += std::polar(1.0, 2 * M_PI * (p - m) * k / N);
        }
        const bool driven = std::abs(plus) > 1e-9 || std::abs(minus) > 1e-9;
        const double expected = driven ? (p == 0 ? 3.0 : 7.0) : 0.0;
        EXPECT_EQ(q.harmonic_weight(m), expected) << "N " << N << " p " << p << " m " << m;
      }
    }
  // Without a group (COINC, and the rotor's own closure), or on one blade: k_T for m = 0, k_M above.
  InflowStateEquations all;
  all.thrust_weight = 3.0, all.moment_weight = 7.0;
  EXPECT_EQ(all.harmonic_weight(0), 3.0);
  EXPECT_EQ(all.harmonic_weight(5), 7.0);
  all.group = 1, all.blades = 1;
  EXPECT_EQ(all.harmonic_weight(0), 3.0);
  EXPECT_EQ(all.harmonic_weight(2), 7.0);
}

}  // namespace imra::aero
