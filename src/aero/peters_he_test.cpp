#include "aero/peters_he.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "fem/gauss_quadrature.hpp"
#include "validation/reference_table.hpp"

// Checks of doc/theory/peters-he-inflow.md, section 8.
namespace imra::aero {
namespace {

constexpr double pi = std::numbers::pi;

double dfact(int k) {
  double v = 1.0;
  for (int i = k; i > 1; i -= 2) v *= i;
  return v;
}

// Pbar_n^m(nu) by the three-term recurrence in the degree (no Condon-Shortley phase), normalized so that
// int_0^1 Pbar^2 dnu = 1: P_m^m = (2m-1)!! (1 - x^2)^(m/2), P_(m+1)^m = (2m+1) x P_m^m,
// (l - m) P_l^m = (2l - 1) x P_(l-1)^m - (l + m - 1) P_(l-2)^m; norm^2 = (2n+1) (n-m)! / (n+m)!.
double pbar(int m, int n, double x) {
  double pmm = dfact(2 * m - 1) * std::pow(std::sqrt(1.0 - x * x), m);
  double prev = 0.0, cur = pmm;
  for (int l = m + 1; l <= n; ++l) {
    const double next = l == m + 1 ? (2 * m + 1) * x * pmm : ((2 * l - 1) * x * cur - (l + m - 1) * prev) / (l - m);
    prev = cur;
    cur = next;
  }
  double ratio = 1.0;  // (n-m)! / (n+m)!
  for (int k = n - m + 1; k <= n + m; ++k) ratio /= k;
  return std::sqrt((2 * n + 1) * ratio) * cur;
}

// The shape at r = sqrt(1 - nu^2).
double shape_at_nu(const std::vector<double>& c, double nu) { return evaluate_polynomial(c, std::sqrt(1.0 - nu * nu)); }

// 16-point Gauss-Legendre on nu in [0, 1]: exact for polynomials in nu of degree <= 31.
template <typename F>
double integrate_nu(F&& f) {
  const auto& q = fem::gauss_legendre(16);
  double s = 0.0;
  for (std::size_t k = 0; k < q.points.size(); ++k) s += q.weights[k] * f(q.points[k]);
  return s;
}

}  // namespace

// (3)-(4): the coefficients, built by the hypergeometric ratio, against Peters & He's explicit sum
// phi_n^m = sqrt((2n+1) H) sum_q (-1)^((q-m)/2) (n+q)!! / ((q-m)!! (q+m)!! (n-q-1)!!) r^q; against
// Pbar_n^m(nu) / nu by the recurrence at 7 radii; and three by hand: phi_1^0 = sqrt 3,
// phi_2^1 = sqrt(15/2) r, phi_3^0 = sqrt 7 (1 - 5/2 r^2).
TEST(PetersHe, ShapesArePbarOverNu) {
  EXPECT_NEAR(peters_he_shape(0, 1)[0], std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(peters_he_shape(1, 2)[1], std::sqrt(7.5), 1e-15);
  EXPECT_EQ(peters_he_shape(1, 2)[0], 0.0);
  EXPECT_NEAR(peters_he_shape(0, 3)[0], std::sqrt(7.0), 1e-15);
  EXPECT_NEAR(peters_he_shape(0, 3)[2], -2.5 * std::sqrt(7.0), 1e-14);
  for (int m = 0; m <= 10; ++m)
    for (int n = m + 1; n <= 17; n += 2) {
      const auto c = peters_he_shape(m, n);
      ASSERT_EQ(c.size(), static_cast<std::size_t>(n));
      const double norm = std::sqrt((2 * n + 1) * peters_he_h(m, n));
      double big = 0.0;
      for (int q = 0; q < n; ++q) {
        const double ref = q >= m && (q - m) % 2 == 0
                               ? norm * ((q - m) / 2 % 2 == 0 ? 1.0 : -1.0) * dfact(n + q) /
                                     (dfact(q - m) * dfact(q + m) * dfact(n - q - 1))
                               : 0.0;
        EXPECT_NEAR(c[static_cast<std::size_t>(q)], ref, 1e-14 * std::abs(ref)) << m << " " << n << " " << q;
        big = std::max(big, std::abs(ref));
      }
      for (double r : {0.0, 0.1, 0.3, 0.5, 0.7, 0.9, 0.97}) {
        const double nu = std::sqrt(1.0 - r * r);
        EXPECT_NEAR(evaluate_polynomial(c, r), pbar(m, n, nu) / nu, 1e-13 * big) << m << " " << n << " " << r;
      }
    }
}

// int_0^1 phi_n^m phi_j^m nu r dr = int_0^1 Pbar_n^m Pbar_j^m dnu = delta_nj, by Gauss in nu (the
// integrand phi(r(nu)) phi(r(nu)) nu^2 is a polynomial of degree n + j in nu).
TEST(PetersHe, ShapesAreOrthonormal) {
  double worst = 0.0;
  for (int m = 0; m <= 8; ++m)
    for (int n = m + 1; n <= 15; n += 2)
      for (int j = m + 1; j <= 15; j += 2) {
        const auto a = peters_he_shape(m, n), b = peters_he_shape(m, j);
        const double g = integrate_nu([&](double nu) { return shape_at_nu(a, nu) * shape_at_nu(b, nu) * nu * nu; });
        worst = std::max(worst, std::abs(g - (n == j ? 1.0 : 0.0)));
      }
  EXPECT_LT(worst, 1e-12);
}

// The truncation: highest power of r <= max_power, m <= max_harmonic, cos for all m, sin for m >= 1.
// (1, 1) is Pitt-Peters' three states; the triangular truncations have 3, 6, 10, 15 states.
TEST(PetersHe, StatesAndLabels) {
  const auto pp = peters_he(DiskFlow{0.0, 0.05, 0.05}, 1, 1);
  ASSERT_EQ(pp.size(), 3);
  EXPECT_EQ(pp.states[0].label, "A0_1");
  EXPECT_EQ(pp.states[1].label, "A1_2");
  EXPECT_EQ(pp.states[2].label, "B1_2");
  EXPECT_TRUE(pp.states[2].sine);
  EXPECT_EQ(pp.states[2].harmonic, 1);
  EXPECT_EQ(pp.states[1].drive, pp.states[1].shape);
  EXPECT_EQ(peters_he_states(2, 2).size(), 6u);
  EXPECT_EQ(peters_he_states(3, 3).size(), 10u);
  EXPECT_EQ(peters_he_states(4, 4).size(), 15u);
  EXPECT_EQ(peters_he_states(0, 4).size(), 3u);  // A0_1 A0_3 A0_5
  const auto s = peters_he_states(2, 3);
  // cos: 01 03 12 14 23; sin: 12 14 23
  ASSERT_EQ(s.size(), 8u);
  EXPECT_EQ(s[3].harmonic, 1);
  EXPECT_EQ(s[3].radial, 4);
  EXPECT_FALSE(s[4].sine);
  EXPECT_TRUE(s[5].sine);
}

// (9)-(10): in hover the gain is the Galerkin projection of momentum theory at each point of the disk,
// Gamma_jn^mm = int_0^1 phi_j^m phi_n^m nu^2 r dr (= int Pbar_j Pbar_n nu dnu, Gauss in nu), and the
// harmonics decouple (Gamma's X-factors vanish for r != m); the diagonal is (2n+1) / (2n(n+1) H_n^m).
TEST(PetersHe, HoverGainIsGalerkinMomentum) {
  const auto states = peters_he_states(6, 12);
  const Eigen::MatrixXd L = peters_he_gain_shape(states, 0.0);
  double worst = 0.0, worst_diag = 0.0;
  for (std::size_t i = 0; i < states.size(); ++i)
    for (std::size_t k = 0; k < states.size(); ++k) {
      const auto &a = states[i], &b = states[k];
      const auto ii = static_cast<Eigen::Index>(i), kk = static_cast<Eigen::Index>(k);
      if (a.sine != b.sine || a.harmonic != b.harmonic) {
        EXPECT_EQ(L(ii, kk), 0.0) << i << " " << k;
        continue;
      }
      const auto pa = peters_he_shape(a.harmonic, a.radial), pb = peters_he_shape(b.harmonic, b.radial);
      const double g = integrate_nu([&](double nu) { return shape_at_nu(pa, nu) * shape_at_nu(pb, nu) * nu * nu * nu; });
      worst = std::max(worst, std::abs(L(ii, kk) - g));
      if (i == k) {
        const int n = a.radial;
        const double d = (2.0 * n + 1) / (2.0 * n * (n + 1) * peters_he_h(a.harmonic, n));
        worst_diag = std::max(worst_diag, std::abs(L(ii, kk) - d));
      }
    }
  EXPECT_LT(worst, 1e-13);
  EXPECT_LT(worst_diag, 1e-14);
  EXPECT_NEAR(L(0, 0), 0.75, 1e-15);  // Gamma_11^00 = int 3 nu^2 r dr = 3/4
}

// Section 8.2: the three states (max_harmonic 1, max_power 1) in Pitt-Peters' variables
// lambda = T a, T = diag(sqrt 3, sqrt(15/2), sqrt(15/2)) (the shapes sqrt 3, sqrt(15/2) r), tau = T C:
// M_eq = T^-1 M T^-1 is Pitt-Peters' M exactly (the disk's added mass 8/(3 pi) and inertia 16/(45 pi));
// L_eq = T L T is Lbar(chi) / V of Peters & HaQuang entry by entry times the constant ratios
// 9/8 (lambda_0 from C_T), 75/64 (lambda_1c from C_c, lambda_1s from C_s), 8/5 (the two skew couplings),
// the same functions of chi and the same signs at every skew.
TEST(PetersHe, ThreeStatesArePittPetersWithOtherWeights) {
  const Eigen::Vector3d T(std::sqrt(3.0), std::sqrt(7.5), std::sqrt(7.5));
  Eigen::Matrix3d ratio;
  ratio << 9.0 / 8.0, 8.0 / 5.0, 0.0,  //
      8.0 / 5.0, 75.0 / 64.0, 0.0,     //
      0.0, 0.0, 75.0 / 64.0;
  for (double mu : {0.0, 0.05, 0.15, 0.3, 0.6}) {
    const DiskFlow f{mu, 0.04, 0.05};
    const auto ph = peters_he(f, 1, 1);
    const auto pp = pitt_peters(f);
    const Eigen::Matrix3d Meq = T.cwiseInverse().asDiagonal() * ph.apparent_mass * T.cwiseInverse().asDiagonal();
    EXPECT_LT((Meq - pp.M).cwiseAbs().maxCoeff(), 1e-15) << mu;
    const Eigen::Matrix3d Leq = T.asDiagonal() * ph.gain_inverse.inverse() * T.asDiagonal();
    const Eigen::Matrix3d expected = pp.L.cwiseProduct(ratio);
    EXPECT_LT((Leq - expected).cwiseAbs().maxCoeff(), 1e-13 * pp.L.cwiseAbs().maxCoeff()) << mu;
    if (mu > 0.0) {
      EXPECT_GT(Leq(1, 0), 0.0);  // more inflow aft from the thrust
    }
  }
}

// Section 8.2: the lowest state alone, a = A0_1, lambda_0 = sqrt 3 a: time constant
// 3 / (2 pi V) = (9/8) 4 / (3 pi V), steady lambda_0 = (9/16) C_T / V = (9/8) of C_T / (2 V).
TEST(PetersHe, LowestStateIsNineEighthsOfPittPeters) {
  const DiskFlow hover{0.0, 0.06, 0.06};
  const double V = mass_flow(hover);
  const auto ph = peters_he(hover, 0, 0);
  ASSERT_EQ(ph.size(), 1);
  const auto e = free_inflow_exponents(ph);
  EXPECT_NEAR(-1.0 / e[0].real(), 3.0 / (2.0 * pi * V), 1e-14);
  EXPECT_NEAR(-1.0 / e[0].real() / (-1.0 / pitt_peters(hover).exponents()[0].real()), 9.0 / 8.0, 1e-14);
  const double CT = 0.006;
  const Eigen::VectorXd a = steady_inflow_states(ph, Eigen::VectorXd::Constant(1, std::sqrt(3.0) * CT));
  EXPECT_NEAR(std::sqrt(3.0) * a[0], 9.0 / 16.0 * CT / V, 1e-16);
}

// Section 8.3: elliptic pressure Delta p = (3/2) C_T nu (blade loading f = 3 C_T r nu, int f dr = C_T) in
// hover: the mean inflow int lambda 2 r dr per C_T / V with the shapes n = 1, 3, .., N is the partial sum of
// (16), sum_n t_n with t_n = -3 (2n+1) c_n^2 / ((n+3)(n-2)), c_n = n!! / (n (n+1) (n-1)!!):
// 9/16, 65/128, 1029/2048, 16419/32768, ... falling monotonically (t_n < 0 for n >= 3) to momentum
// theory's 1/2 (Parseval). The drive and the mean by Gauss in nu; up to 11 shapes (max_power 20).
TEST(PetersHe, HoverMeanInflowConvergesToMomentum) {
  const DiskFlow hover{0.0, 0.05, 0.05};
  const double V = mass_flow(hover), CT = 0.005;
  double partial = 0.0, last = 1.0;
  for (int power = 0; power <= 20; power += 2) {
    const int n = power + 1;
    const double c = dfact(n) / (n * (n + 1.0) * dfact(n - 1));
    partial += -3.0 * (2 * n + 1) * c * c / ((n + 3.0) * (n - 2.0));
    const auto model = peters_he(hover, 0, power);
    Eigen::VectorXd tau(model.size());
    for (int j = 0; j < model.size(); ++j) {
      const auto& w = model.states[static_cast<std::size_t>(j)].drive;
      // int_0^1 3 C_T r nu w(r) dr = int_0^1 3 C_T nu^2 w(r(nu)) dnu (r dr = nu dnu)
      tau[j] = integrate_nu([&](double x) { return 3.0 * CT * x * x * shape_at_nu(w, x); });
    }
    const Eigen::VectorXd a = steady_inflow_states(model, tau);
    double mean = 0.0;
    for (int j = 0; j < model.size(); ++j) {
      const auto& p = model.states[static_cast<std::size_t>(j)].shape;
      mean += a[j] * integrate_nu([&](double x) { return 2.0 * x * shape_at_nu(p, x); });
    }
    mean /= CT / V;
    EXPECT_NEAR(mean, partial, 1e-13) << n;
    if (n == 1) {
      EXPECT_NEAR(mean, 9.0 / 16.0, 1e-15);
    }
    if (n == 3) {
      EXPECT_NEAR(mean, 65.0 / 128.0, 1e-15);
    }
    if (n == 5) {
      EXPECT_NEAR(mean, 1029.0 / 2048.0, 1e-15);
    }
    EXPECT_LT(mean, last);
    EXPECT_GT(mean, 0.5);
    last = mean;
  }
  EXPECT_NEAR(last - 0.5, 5.6125e-5, 1e-8);  // 11 shapes: 1/2 - 1099635048983/2199023255552
}

// Section 8.4: hover exponents. The cos and sin states of the highest harmonic M of the truncation (M, M)
// (n = M + 1, alone in its block) and the single state A0_1 of (0, 0) have
// -1 / tau = -pi n (n + 1) V / (2n + 1) (K Gamma = (2n+1) / (pi n (n+1)), H cancels). The block
// (A0_1, A0_3): the two roots of det(K Gamma - tau I) = 0 with K = (2/pi) diag(1, 4/9),
// Gamma = [[3/4, sqrt 21 / 24], [sqrt 21 / 24, 21/32]] (hover, section 8.3), by the quadratic formula.
TEST(PetersHe, HoverTimeConstants) {
  const DiskFlow hover{0.0, 0.07, 0.07};
  const double V = mass_flow(hover);
  for (int M = 0; M <= 5; ++M) {
    // max_power = M: harmonic M has the one radial shape n = M + 1, in cos and sin.
    const auto model = peters_he(hover, M, M);
    const auto e = free_inflow_exponents(model);
    const int n = M + 1;
    const double want = -pi * n * (n + 1) * V / (2.0 * n + 1);
    int hits = 0;
    for (const auto& x : e)
      if (std::abs(x - want) < 1e-12 * std::abs(want)) ++hits;
    EXPECT_EQ(hits, M == 0 ? 1 : 2) << M;
    for (const auto& x : e) EXPECT_LT(x.real(), 0.0);
  }
  const auto two = peters_he(hover, 0, 2);
  const auto e = free_inflow_exponents(two);
  const double k0 = 2.0 / pi, k3 = 2.0 / pi * 4.0 / 9.0, g11 = 0.75, g13 = std::sqrt(21.0) / 24.0, g33 = 21.0 / 32.0;
  // K Gamma (row-scaled): [[k0 g11, k0 g13], [k3 g13, k3 g33]]
  const double tr = k0 * g11 + k3 * g33, det = k0 * k3 * (g11 * g33 - g13 * g13);
  const double t1 = 0.5 * (tr + std::sqrt(tr * tr - 4 * det)), t2 = 0.5 * (tr - std::sqrt(tr * tr - 4 * det));
  ASSERT_EQ(e.size(), 2u);
  EXPECT_NEAR(e[0].real(), -V / t1, 1e-13);
  EXPECT_NEAR(e[1].real(), -V / t2, 1e-13);
  EXPECT_EQ(e[0].imag(), 0.0);
}

// Section 5a / 8.5: the skewed-wake gain (12)-(13) against the second method of
// tools/peters_he_skewed_gain.py (reference/peters_he_skewed_gain.csv): the convective pressure of each mode
// integrated along the inclined stream line and projected on the modes, no closed form used. All entries
// of the truncation (3, 3) between its cos states (6 x 5 columns) and sin states (4 x 3) at chi = 30, 60,
// 80 deg, each within its quadrature tolerance of the table.
TEST(PetersHe, SkewedGainIsTheStreamLineIntegralOfThePressure) {
  const auto t = validation::read_reference_table(std::string(IMRA_SOURCE_DIR) + "/reference", "peters_he_skewed_gain");
  const auto states = peters_he_states(3, 3);
  auto find = [&](int m, int n, bool sine) {
    for (std::size_t i = 0; i < states.size(); ++i)
      if (states[i].harmonic == m && states[i].radial == n && states[i].sine == sine) return static_cast<Eigen::Index>(i);
    ADD_FAILURE() << "no state " << m << " " << n;
    return Eigen::Index{0};
  };
  int checked = 0;
  for (const auto& [id, v] : t.values) {
    if (id.rfind("tol_", 0) == 0) continue;
    int deg = 0, r = 0, j = 0, m = 0, n = 0;
    char cs = 0;
    ASSERT_EQ(std::sscanf(id.c_str(), "%d_%c_%d_%d_%d_%d", &deg, &cs, &r, &j, &m, &n), 6) << id;
    const bool sine = cs == 's';
    const Eigen::MatrixXd L = peters_he_gain_shape(states, deg * pi / 180.0);
    const double tol = t.values.at("tol_" + id).value;
    const double got = L(find(r, j, sine), find(m, n, sine));
    EXPECT_NEAR(got, v.value, tol) << id;
    ++checked;
  }
  EXPECT_EQ(checked, 3 * (6 * 5 + 4 * 3));
}

// The free inflow M a' + L^-1 a = 0 is stable at every skew: for the truncations (2, 2), (4, 4), (6, 6)
// (6, 15, 28 states) at chi = 0 .. 89 deg (mu = lambda tan chi), every exponent has Re < 0 (a property,
// as Pitt-Peters' FreeInflowIsStableAtEverySkew checks for the three states; measured: the least damped
// Re / V is -2.006 for each of these, at chi = 0).
TEST(PetersHe, FreeInflowIsStableAtEverySkew) {
  for (int P : {2, 4, 6}) {
    double worst = -1e300;
    for (int deg = 0; deg <= 89; ++deg) {
      const double chi = deg * pi / 180.0, lambda = 0.05;
      const DiskFlow f{lambda * std::tan(chi), lambda, 0.03};
      const auto model = peters_he(f, P, P);
      const auto e = free_inflow_exponents(model);
      ASSERT_EQ(static_cast<int>(e.size()), model.size());
      worst = std::max(worst, e[0].real() / mass_flow(f));
    }
    EXPECT_LT(worst, 0.0) << P;
  }
}

// The skewed gain at chi -> 0 is the hover gain; the (0,1) row's flow parameter is V (perturbation) or
// V_T (steady model).
TEST(PetersHe, SkewedGainTendsToHoverAndFlowParameter) {
  const auto states = peters_he_states(4, 6);
  const Eigen::MatrixXd h = peters_he_gain_shape(states, 0.0);
  const Eigen::MatrixXd s = peters_he_gain_shape(states, 1e-9);
  EXPECT_LT((s - h).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_GT((peters_he_gain_shape(states, 0.3) - h).cwiseAbs().maxCoeff(), 0.05);
  const DiskFlow hover{0.0, 0.05, 0.05};
  const auto p = peters_he(hover, 2, 2), q = peters_he(hover, 2, 2, PetersHeFlow::steady);
  // row 0 scales by V_T / V = 1/2 in hover, the others not
  EXPECT_NEAR((q.gain_inverse.row(0) - 0.5 * p.gain_inverse.row(0)).cwiseAbs().maxCoeff(), 0.0, 1e-14);
  EXPECT_LT((q.gain_inverse.bottomRows(5) - p.gain_inverse.bottomRows(5)).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(PetersHe, BadArgumentsThrow) {
  const DiskFlow hover{0.0, 0.05, 0.05};
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no throw");
  };
  EXPECT_NE(message([&] { peters_he(hover, -1, 2); }).find("max_harmonic must be >= 0, got -1"), std::string::npos);
  EXPECT_NE(message([&] { peters_he(hover, 0, -1); }).find("max_power"), std::string::npos);
  EXPECT_NE(message([&] { peters_he(hover, 3, 2); }).find("exceeds max_power"), std::string::npos);
  EXPECT_NE(message([&] { peters_he(DiskFlow{0.0, 0.0, 0.0}, 1, 1); }).find("no flow through the disk"),
            std::string::npos);
  // windmill brake state with lambda (lambda + lambda_i) < 0 in hover: V < 0
  EXPECT_NE(message([&] { peters_he(DiskFlow{0.0, 0.05, -0.1}, 1, 1); }).find("mass-flow parameter V must be > 0"),
            std::string::npos);
  EXPECT_NE(message([&] { peters_he_shape(1, 3); }).find("m + n odd"), std::string::npos);
  EXPECT_NE(message([&] { steady_inflow_states(peters_he(hover, 1, 1), Eigen::VectorXd::Zero(2)); })
                .find("tau has 2 entries"),
            std::string::npos);
}

}  // namespace imra::aero
