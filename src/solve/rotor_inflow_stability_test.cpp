// All N blades coupled through the fixed-frame inflow states (solve/rotor_inflow_stability.hpp;
// doc/theory/dynamic-inflow.md, "All N blades"): checks against the single-blade analyses where the
// rotor's interblade phase groups decouple exactly.
#include "solve/rotor_inflow_stability.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "aero/dynamic_inflow.hpp"
#include "solve/harmonic_balance_trim.hpp"
#include "solve/parallel_equations.hpp"
#include "solve/test_blade.hpp"
#include "solve/trim.hpp"

namespace imra::solve {
namespace {

test::Blade three_mode_blade() {
  test::Blade b;
  b.rotor = model::baseline_rotor();
  b.rotor.air_density = 5.5 / 3.0 / (2 * M_PI * 0.055);
  b.modes = fem::rotating_modes(b.rotor, 8, 0.0);
  model::ModeSelection sel;
  sel.n_lag = 1, sel.n_flap = 1, sel.n_torsion = 1;
  b.basis = fem::select_modal_basis(b.modes, sel);
  return b;
}

BladeEquations equations(const test::Blade& b, bool states, bool air = true) {
  model::StructuralOptions so;
  so.path = model::StructuralPath::Explicit;
  so.jacobian = model::JacobianMethod::Analytic;
  AeroOptions ao;
  if (states) ao.inflow_states = aero::pitt_peters_labels();
  ao.aerodynamics = air;
  return BladeEquations(b.rotor, b.modes, b.basis, 8, so, ao);
}

// Hover at theta0 = 8 deg on a given uniform inflow, and the steady response (harmonic balance).
struct HoverPoint {
  FlightState f;
  PeriodicResponse r;
};
HoverPoint hover(const BladeEquations& eq) {
  HoverPoint h;
  h.f.controls.theta0 = 8.0 * M_PI / 180;
  h.f.stream.inflow.lambda_induced = 0.045;
  HarmonicBalanceOptions o;
  o.harmonics = 2;
  o.tolerance = 1e-11;
  const TrimResult t = trim_harmonic_balance(eq, TrimProblem(h.f), o);
  EXPECT_TRUE(t.converged) << t.message;
  h.r = resample(t.response, 24);
  const aero::PittPeters p = aero::pitt_peters({0.0, 0.045, 0.045});
  h.f.inflow_states.model = aero::pitt_peters_states(p);
  return h;
}

// |eta_a - eta_b| with the imaginary parts compared modulo 1 (the Floquet ambiguity).
double distance(std::complex<double> a, std::complex<double> b) {
  double di = std::remainder(a.imag() - b.imag(), 1.0);
  return std::hypot(a.real() - b.real(), di);
}
// The nearest exponent among `pool` (only those of group `group` if >= 0).
double nearest(std::complex<double> eta, const RotorInflowStability& s, int group) {
  double d = 1e300;
  for (const RotorExponent& e : s.exponents)
    if (group < 0 || e.group == group) d = std::min(d, distance(eta, e.exponent.exponent));
  return d;
}

StabilityOptions floquet_only(const ParallelEquations& par) {
  StabilityOptions o;
  o.route = StabilityRoute::Floquet;
  o.relative_tolerance = 1e-11;
  o.parallel = &par;
  return o;
}

}  // namespace

// In vacuum the blades do not see the inflow and do not drive it: the rotor's exponents are the
// single blade's, each N times, and the free inflow's (aero::PittPeters::exponents).
TEST(RotorInflowStability, VacuumIsNBladesAndTheFreeInflow) {
  const test::Blade b = three_mode_blade();
  const BladeEquations with = equations(b, true, false), without = equations(b, false, false);
  const HoverPoint h = hover(without);
  const ParallelEquations par(2);
  const RotorInflowStability s = rotor_inflow_stability(with, h.f, h.r, floquet_only(par));
  const int N = b.rotor.n_blades;
  ASSERT_EQ(s.states, 2 * with.size() * N + 3);
  ASSERT_EQ(static_cast<int>(s.exponents.size()), s.states);
  const StabilityResult single = floquet_stability(without, h.f, h.r, floquet_only(par));
  for (const IdentifiedExponent& e : single.all) {
    int count = 0;
    for (const RotorExponent& r : s.exponents)
      if (distance(e.exponent.exponent, r.exponent.exponent) < 1e-8) ++count;
    EXPECT_EQ(count, N) << e.exponent.exponent;
  }
  const aero::PittPeters p = aero::pitt_peters({0.0, 0.045, 0.045});
  for (const std::complex<double>& eta : p.exponents()) EXPECT_LT(nearest(eta, s, -1), 1e-8) << eta;
}

// In hover the interblade phase groups decouple. The collective group (p = 0) drives lambda_0 alone
// (the blades' first moments cancel, sum_k cos psi_k = 0), which is the single-blade closure COLLECT
// (k_T = N, k_M = 0) exactly: its blade exponents and INFL0 are the rotor's p = 0 exponents. The
// differential group (p = N/2) drives no state (sum_k (-1)^k cos psi_k = 0): its exponents are the
// blade's without inflow states.
TEST(RotorInflowStability, HoverGroupsAreTheExactSingleBladeClosures) {
  const test::Blade b = three_mode_blade();
  const BladeEquations with = equations(b, true), without = equations(b, false);
  HoverPoint h = hover(without);
  const ParallelEquations par(2);
  const RotorInflowStability s = rotor_inflow_stability(with, h.f, h.r, floquet_only(par));
  const int N = b.rotor.n_blades, n = with.size();
  FlightState collective = h.f;
  collective.inflow_states.thrust_weight = N, collective.inflow_states.moment_weight = 0.0;
  const StabilityResult c = floquet_stability(with, collective, h.r, floquet_only(par));
  // The closure's two cyclic states are not driven (k_M = 0): their exponents are the free inflow's
  // -45 pi V / 32, one-way coupled into the blade; the rest are the rotor's p = 0 group.
  const aero::PittPeters p = aero::pitt_peters({0.0, 0.045, 0.045});
  const double free_cyclic = -45.0 * M_PI * p.V / 32.0;
  int compared = 0;
  for (const IdentifiedExponent& e : c.all) {
    if (std::abs(e.exponent.exponent - std::complex<double>(free_cyclic, 0.0)) < 1e-9) continue;
    EXPECT_LT(nearest(e.exponent.exponent, s, 0), 1e-7) << e.exponent.exponent << " mode " << e.mode;
    ++compared;
  }
  EXPECT_EQ(compared, 2 * n + 1);
  const StabilityResult none = floquet_stability(without, h.f, h.r, floquet_only(par));
  for (const IdentifiedExponent& e : none.all)
    EXPECT_LT(nearest(e.exponent.exponent, s, N / 2), 1e-8) << e.exponent.exponent;
}

// The same numbers on 1 and 2 threads (the linearizations' and the columns' partitions are fixed).
TEST(RotorInflowStability, ThreadCountDoesNotChangeTheExponents) {
  const test::Blade b = three_mode_blade();
  const BladeEquations with = equations(b, true), without = equations(b, false);
  HoverPoint h = hover(without);
  h.f.controls.theta1c = 0.02;  // not axisymmetric: every coupling block varies with psi
  const ParallelEquations one(1), two(2);
  const RotorInflowStability s1 = rotor_inflow_stability(with, h.f, h.r, floquet_only(one));
  const RotorInflowStability s2 = rotor_inflow_stability(with, h.f, h.r, floquet_only(two));
  ASSERT_EQ(s1.exponents.size(), s2.exponents.size());
  for (size_t k = 0; k < s1.exponents.size(); ++k)
    EXPECT_EQ(s1.exponents[k].exponent.exponent, s2.exponents[k].exponent.exponent) << k;
}

}  // namespace imra::solve
