// The vibratory hub loads (doc/theory/vibratory-hub-loads.md): the N-blade sum against the
// steady rotor loads, the cancellation of the non-pN harmonics, the rotating-to-fixed
// transfer relations as a second method, and the hinge-spring moments of an articulated
// blade hinged at the axis (Johnson, Helicopter Theory, 1980: the hub moment of a flapping
// rotor, 2 C_My / (sigma a) = -(nu^2 - 1) / gamma beta_1c, 2 C_Mx / (sigma a) = (nu^2 - 1) / gamma beta_1s).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "fem/displacement_field.hpp"
#include "model/uniform_rotor.hpp"
#include "solve/fourier.hpp"
#include "solve/harmonic_balance_trim.hpp"
#include "solve/hub_loads.hpp"
#include "solve/quasilinearization.hpp"
#include "solve/test_blade.hpp"

namespace imra::solve {
namespace {

using test::Blade;


using test::explicit_equations;

FlightState forward_flight(double mu) {
  FlightState f;
  f.controls = {0.14, 0.02, -0.06};
  f.stream.mu_x = mu;
  f.stream.inflow.lambda_induced = 0.03;
  f.stream.inflow.lambda_free = 0.01;
  return f;
}

PeriodicResponse periodic_response(const BladeEquations& eq, const FlightState& f, int harmonics, int points) {
  HarmonicBalanceOptions o;
  o.harmonics = harmonics;
  o.tolerance = 1e-11;
  const TrimResult t = trim_harmonic_balance(eq, TrimProblem(f), o);
  EXPECT_TRUE(t.converged) << t.message;
  return resample(t.response, points);
}

// Complex harmonics c_h (h = -H..H) of a complex periodic signal sampled at N uniform azimuths.
std::complex<double> complex_harmonic(const Eigen::VectorXd& re, const Eigen::VectorXd& im, int h) {
  const int N = static_cast<int>(re.size());
  std::complex<double> c = 0.0;
  for (int j = 0; j < N; ++j)
    c += std::complex<double>(re[j], im[j]) * std::exp(std::complex<double>(0.0, -kTwoPi * h * j / N));
  return c / static_cast<double>(N);
}

TEST(HubLoads, SteadyPartIsTheRotorLoadsAndOnlyPNHarmonicsSurvive) {
  const Blade b = test::baseline();
  const BladeEquations eq = explicit_equations(b);
  const FlightState f = forward_flight(0.3);
  for (int points : {36, 35}) {  // 4 blades on the grid, and between grid points (the interpolant)
    const PeriodicResponse r = periodic_response(eq, f, 8, points);
    const VibratoryHubLoads v = vibratory_hub_loads(eq, r, f, 3);
    const RotorLoads L = rotor_loads(eq, r, f);
    LoadVector steady;
    steady << L.force, L.moment;
    EXPECT_LT((v.steady - steady).cwiseAbs().maxCoeff(), 1e-14 * v.scale) << points;
    EXPECT_GT(v.scale, 1e-3);
    EXPECT_LT(v.other_harmonics, 1e-14 * v.scale) << points;
    ASSERT_EQ(v.harmonics.size(), 3u);
    EXPECT_EQ(v.harmonics[0].order, 4);
    EXPECT_EQ(v.harmonics[2].order, 12);
    // The 4/rev loads are real (not round-off): the lift harmonics 3, 4, 5 of forward flight.
    EXPECT_GT(v.harmonics[0].amplitude().head<3>().maxCoeff(), 1e-3 * v.steady[2]);
  }
}

TEST(HubLoads, PNHarmonicsFollowFromTheRotatingHarmonics) {
  // Second method (doc/theory/vibratory-hub-loads.md, "Transfer relations"): with the blade's
  // root loads in complex form, in-plane r = r_x + i r_y and c_h its harmonics, the fixed-frame
  // in-plane hub load X + i Y has the harmonics N c_(m-1) (e^{i m psi}) for m = pN and zero
  // otherwise; the axial components (F_z, M_z) have N times the blade's pN harmonics.
  const Blade b = test::baseline();
  const BladeEquations eq = explicit_equations(b);
  const FlightState f = forward_flight(0.35);
  const PeriodicResponse r = periodic_response(eq, f, 8, 48);
  const VibratoryHubLoads v = vibratory_hub_loads(eq, r, f, 3);
  const int B = v.blades;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(r.points());
  for (const HubHarmonic& h : v.harmonics) {
    const int m = h.order;
    for (int part : {0, 3}) {  // force, moment
      const Eigen::VectorXd rx = v.root.row(part).transpose(), ry = v.root.row(part + 1).transpose();
      const Eigen::VectorXd rz = v.root.row(part + 2).transpose();
      // X + i Y = N (c_(m-1) e^{i m psi} + c_(-m-1) e^{-i m psi}): cos and sin coefficients.
      const std::complex<double> p = static_cast<double>(B) * complex_harmonic(rx, ry, m - 1),
                                 q = static_cast<double>(B) * complex_harmonic(rx, ry, -m - 1);
      const std::complex<double> cosine = p + q, sine = std::complex<double>(0, 1) * (p - q);
      const double tol = 1e-13 * v.scale;
      EXPECT_NEAR(h.cos[part], cosine.real(), tol) << m << " " << part;
      EXPECT_NEAR(h.cos[part + 1], cosine.imag(), tol) << m << " " << part;
      EXPECT_NEAR(h.sin[part], sine.real(), tol) << m << " " << part;
      EXPECT_NEAR(h.sin[part + 1], sine.imag(), tol) << m << " " << part;
      const std::complex<double> z = static_cast<double>(B) * complex_harmonic(rz, zero, m);
      EXPECT_NEAR(h.cos[part + 2], 2 * z.real(), tol) << m << " " << part;
      EXPECT_NEAR(h.sin[part + 2], -2 * z.imag(), tol) << m << " " << part;
    }
  }
}


// A uniform blade hinged at the rotation axis (ROOT ARTICUL, e = 0) with flap, lag and
// pitch-link springs, stiff in bending and torsion: the hinges carry all the moment.
Blade articulated_blade(int modes_per_kind) {
  model::SectionProperties p;
  p.mass = 1.0;
  p.ei_flap = 2000.0;
  p.ei_lag = 4000.0;
  p.gj = 500.0;
  p.km1 = 0.005;
  p.km2 = 0.02;
  p.chord = 0.06;
  Blade b;
  b.rotor = model::uniform_rotor(p);
  b.rotor.root.type = model::RootType::Articulated;
  b.rotor.root.k_flap = 0.07;   // nu_beta^2 = 1 + 3 K_beta = 1.21
  b.rotor.root.k_lag = 0.1;
  b.rotor.root.k_pitch = 0.002;
  b.rotor.airfoil.cd0 = 0.0;  // all loads vanish with the pitch and inflow (the scaling check)
  b.rotor.air_density = 6.0 / 3.0 / (2 * M_PI * 0.06);  // Lock number 6
  b.modes = fem::rotating_modes(b.rotor, 8, 0.0);
  model::ModeSelection sel;
  sel.n_lag = modes_per_kind, sel.n_flap = modes_per_kind, sel.n_torsion = modes_per_kind;
  b.basis = fem::select_modal_basis(b.modes, sel);
  return b;
}

// The hinge-spring moments on the hub (rotating frame, coefficient form) at every azimuth, the
// blade's root moments from its integrated loads, and the hub's steady and 4/rev moments.
struct SpringBalance {
  double relative[3] = {0, 0, 0};  // max |root - spring| / max |flap spring moment|, per moment component
  double lag_relative = 0;         // max |root - spring| / max |lag spring moment|
  double steady_x = 0, steady_y = 0, johnson_x = 0, johnson_y = 0, scale = 0;
  std::complex<double> quad4 = 0, quad4_springs = 0;  // 4/rev in-plane hub moment: cos part, X + i Y
};

SpringBalance spring_balance(double loading) {
  const Blade b = articulated_blade(1);
  const BladeEquations eq = explicit_equations(b);
  FlightState f = forward_flight(0.3);
  f.controls = {loading * 0.10, loading * 0.03, -loading * 0.05};
  f.stream.inflow.lambda_induced = loading * 0.02;
  f.stream.inflow.lambda_free = 0.0;
  const PeriodicResponse r = periodic_response(eq, f, 10, 48);
  const VibratoryHubLoads v = vibratory_hub_loads(eq, r, f, 1);
  const double s = 1.0 / (M_PI * b.rotor.air_density);
  const int N = r.points(), B = b.rotor.n_blades;
  Eigen::MatrixXd spring(3, N);
  for (int j = 0; j < N; ++j) {
    const fem::FieldValues d = eq.deflection_at(r.y.col(j), 0.0);
    spring.col(j) << s * b.rotor.root.k_pitch.value() * d[fem::kFieldPhi], -s * b.rotor.root.k_flap * d[fem::kFieldWx],
        s * b.rotor.root.k_lag * d[fem::kFieldVx];
  }
  SpringBalance out;
  for (int c = 0; c < 3; ++c)
    out.relative[c] = (v.root.row(3 + c) - spring.row(c)).cwiseAbs().maxCoeff() / spring.row(1).cwiseAbs().maxCoeff();
  out.lag_relative = (v.root.row(5) - spring.row(2)).cwiseAbs().maxCoeff() / spring.row(2).cwiseAbs().maxCoeff();
  // Johnson's steady hub moments from the first harmonics of the hinge angles:
  // M_x = (N/2) (K_theta phi_1c + K_beta beta_1s), M_y = (N/2) (K_theta phi_1s - K_beta beta_1c).
  Eigen::VectorXd beta(N), phi(N);
  for (int j = 0; j < N; ++j) {
    const fem::FieldValues d = eq.deflection_at(r.y.col(j), 0.0);
    beta[j] = d[fem::kFieldWx], phi[j] = d[fem::kFieldPhi];
  }
  const Eigen::VectorXd bh = harmonics_of(beta, 1), ph = harmonics_of(phi, 1);
  const double kb = s * b.rotor.root.k_flap, kt = s * b.rotor.root.k_pitch.value();
  out.johnson_x = 0.5 * B * (kt * ph[1] + kb * bh[2]);
  out.johnson_y = 0.5 * B * (kt * ph[2] - kb * bh[1]);
  out.steady_x = v.steady[3];
  out.steady_y = v.steady[4];
  out.scale = std::hypot(out.johnson_x, out.johnson_y);
  // 4/rev: the cos part of X + i Y, N (c_3 + c_-5) of the rotating in-plane moment, from the springs.
  const Eigen::VectorXd mx = spring.row(0).transpose(), my = spring.row(1).transpose();
  out.quad4_springs = static_cast<double>(B) * (complex_harmonic(mx, my, 3) + complex_harmonic(mx, my, -5));
  out.quad4 = {v.harmonics.at(0).cos[3], v.harmonics.at(0).cos[4]};
  return out;
}

TEST(HubLoads, ArticulatedBladeHubMomentsAreTheHingeSpringMoments) {
  // Hinges at the axis: the hub moments are the hinge-spring moments (doc/theory/vibratory-hub-
  // loads.md, section 3). The blade equations' kinematics are of second order in the rotations,
  // so the balance is exact to first order: the difference vanishes faster than the loads when
  // the controls and inflow (and with them every deflection) are scaled down. Measured: the flap
  // and torsion differences, relative to the flap moment, fall by 4 when the loading halves
  // (0.72 %, 0.18 %, 0.045 % at loading 1, 1/2, 1/4).
  const SpringBalance a = spring_balance(1.0), h = spring_balance(0.5), q = spring_balance(0.25);
  for (int c = 0; c < 2; ++c) {  // torsion, flap
    EXPECT_LT(a.relative[c], 1e-2) << c;
    EXPECT_LT(h.relative[c], 0.3 * a.relative[c]) << c;
    EXPECT_LT(q.relative[c], 0.3 * h.relative[c]) << c;
  }
  // Lag: a difference of 1.7 % to 2.0 % of the lag moment that does not fall with the loading
  // (not explained; doc/theory/vibratory-hub-loads.md, section 3). Bounded here, not claimed.
  for (const SpringBalance* s : {&a, &h, &q}) EXPECT_LT(s->lag_relative, 2.5e-2);
  EXPECT_LT(a.relative[1], 7.5e-3);  // flap: 0.72 % at beta ~ 0.04 rad
  // Johnson's steady hub moments: 0.7 % and 1.0 % at loading 1, a quarter of that at 1/2.
  const double da = std::hypot(a.steady_x - a.johnson_x, a.steady_y - a.johnson_y) / a.scale,
               dh = std::hypot(h.steady_x - h.johnson_x, h.steady_y - h.johnson_y) / h.scale;
  EXPECT_LT(da, 1.5e-2);
  EXPECT_LT(dh, 0.3 * da);
  // The 4/rev hub moments from the 3/rev and 5/rev hinge moments: these harmonics are themselves
  // small (1 % of the steady moment), so the second-order terms weigh more: 14 % at loading 1,
  // 4 % at 1/2.
  const double qa = std::abs(a.quad4 - a.quad4_springs) / std::abs(a.quad4_springs),
               qh = std::abs(h.quad4 - h.quad4_springs) / std::abs(h.quad4_springs);
  EXPECT_LT(qa, 0.2);
  EXPECT_LT(qh, 0.4 * qa);
}

}  // namespace
}  // namespace imra::solve
