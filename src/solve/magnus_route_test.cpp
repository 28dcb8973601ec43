// The Magnus route, the default integrator of quasilinearization's linear periodic solves and of
// the Floquet transition matrix (doc/theory/floquet.md, "Magnus integrator"), against the CVODE
// Adams route it replaced as the default: the periodic response to the quasilinearization
// tolerance and every characteristic exponent to 1e-8 of its size, on the explicit and the fully
// implicit blade and on blades with extra first-order states (Pitt-Peters inflow states, airfoil
// states). The hover check against the constant-coefficient eigenproblem is
// ForwardFlight.HoverExponentsAreTheConstantSystemEigenvalues (the Floquet route, Magnus by default).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <complex>
#include <limits>

#include "solve/fourier.hpp"
#include "solve/periodic_response.hpp"
#include "solve/quasilinearization.hpp"
#include "solve/stability.hpp"
#include "solve/extra_states_check.hpp"
#include "solve/test_blade.hpp"

namespace imra::solve {
namespace {

BladeEquations blade(const test::Blade& b, model::StructuralPath path, bool inflow_states, int airfoil_states) {
  model::StructuralOptions so;
  so.path = path;
  so.jacobian = path == model::StructuralPath::Explicit ? model::JacobianMethod::Analytic
                                                        : model::JacobianMethod::Automatic;
  AeroOptions ao;
  if (inflow_states) ao.inflow_states = aero::pitt_peters_labels();
  ao.airfoil_states = airfoil_states;
  return BladeEquations(b.rotor, b.modes, b.basis, 8, so, ao);
}

PeriodicResponse rest(int n, int extra, int azimuths) {
  PeriodicResponse r;
  r.psi = uniform_azimuths(azimuths);
  r.y = Eigen::MatrixXd::Zero(n, azimuths), r.yd = r.y, r.ydd = r.y;
  r.w = Eigen::MatrixXd::Zero(extra, azimuths), r.wd = r.w;
  return r;
}

// The response by quasilinearization from rest by both integrators: each converged, the two
// within the tolerance of each other.
PeriodicResponse compare_responses(const BladeEquations& eq, const FlightState& f) {
  QuasilinearizationOptions o;
  o.azimuths = 36;
  o.tolerance = 1e-8;
  const PeriodicResponse start = rest(eq.size(), 0, o.azimuths);
  o.magnus = true;
  const PeriodicResponse m = quasilinearization(eq, f, start, o);
  o.magnus = false;
  const PeriodicResponse a = quasilinearization(eq, f, start, o);
  EXPECT_TRUE(m.converged);
  EXPECT_TRUE(a.converged);
  EXPECT_GT(m.y.cwiseAbs().maxCoeff(), 1e-3);  // a deflected response, not rest
  EXPECT_LT((m.y - a.y).cwiseAbs().maxCoeff(), o.tolerance);
  EXPECT_LT((m.yd - a.yd).cwiseAbs().maxCoeff(), o.tolerance);
  EXPECT_LT(max_residual(eq, m, f), o.tolerance);
  return m;
}

// Every resolved exponent of the Magnus route within 1e-8 |eta| of the Adams route's nearest one
// (both at rtol 1e-11, atol 1e-13), the least damped one's real part within 1e-8 of itself; returns
// the largest relative difference. Resolved: multiplier |Lambda| >= 1e-3 (Re eta >= -1.1/rev). A
// multiplier is known only to about the absolute tolerance, so an exponent to about
// atol / (2 pi |Lambda|) (doc/theory/floquet.md, "Numerics"): the airfoil states' exponents,
// Re eta = -4 to -6/rev, have |Lambda| = 1e-11 to 1e-16 and are not resolved by either integrator.
double compare_exponents(const BladeEquations& eq, const FlightState& f, const PeriodicResponse& r) {
  StabilityOptions so;
  so.route = StabilityRoute::Floquet;
  so.magnus = true;
  const StabilityResult m = floquet_stability(eq, f, r, so);
  so.magnus = false;
  const StabilityResult a = floquet_stability(eq, f, r, so);
  EXPECT_EQ(m.all.size(), static_cast<size_t>(eq.state_size()));
  EXPECT_EQ(a.all.size(), m.all.size());
  double worst = 0.0;
  size_t least = 0;
  int resolved = 0;
  for (size_t k = 0; k < m.all.size(); ++k) {
    if (std::abs(m.all[k].exponent.multiplier) < 1e-3) continue;
    ++resolved;
    const std::complex<double> e(m.all[k].damping, m.all[k].frequency);
    double best = std::numeric_limits<double>::infinity();
    for (const IdentifiedExponent& x : a.all) best = std::min(best, std::abs(e - std::complex<double>(x.damping, x.frequency)));
    EXPECT_LT(best, 1e-8 * std::abs(e)) << "exponent " << k << ": " << e;
    worst = std::max(worst, best / std::abs(e));
    if (m.all[k].damping > m.all[least].damping) least = k;
  }
  double d = std::numeric_limits<double>::infinity();
  for (const IdentifiedExponent& x : a.all)
    if (std::abs(x.frequency - m.all[least].frequency) < 1e-6) d = std::min(d, std::abs(x.damping - m.all[least].damping));
  EXPECT_LT(d, 1e-8 * std::abs(m.all[least].damping)) << "least damped " << m.all[least].damping;
  EXPECT_GE(resolved, 2 * eq.size());  // every blade mode's pair at least
  std::printf("%d of %d exponents resolved; largest relative difference %.2e; least damped %.6f, difference %.2e\n",
              resolved, eq.state_size(), worst, m.all[least].damping, d);
  return worst;
}

}  // namespace

TEST(MagnusRoute, ExplicitAndFullyImplicitBladeResponseAndExponents) {
  const test::Blade b = test::baseline();
  const FlightState f = test::flight_with_inflow_equations(b, 0.3);
  for (model::StructuralPath path : {model::StructuralPath::Explicit, model::StructuralPath::FullyImplicit}) {
    SCOPED_TRACE(path == model::StructuralPath::Explicit ? "explicit" : "fully implicit");
    const BladeEquations eq = blade(b, path, false, 0);
    const PeriodicResponse r = compare_responses(eq, f);
    compare_exponents(eq, f, r);
  }
}

// The extra states enter the stability analysis only (the response is that of the blade without
// them, as in the forward-flight analysis): A(psi) about that response with the states at zero.
TEST(MagnusRoute, ExponentsWithInflowAndAirfoilStates) {
  const test::Blade b = test::baseline();
  const FlightState f = test::flight_with_inflow_equations(b, 0.3);
  const PeriodicResponse r = compare_responses(blade(b, model::StructuralPath::Explicit, false, 0), f);
  for (const auto& [inflow, airfoil] : {std::pair{true, 0}, std::pair{false, 4}, std::pair{true, 4}}) {
    const BladeEquations eq = blade(b, model::StructuralPath::Explicit, inflow, airfoil);
    ASSERT_EQ(eq.extra_states(), (inflow ? 3 : 0) + eq.airfoil_count());
    PeriodicResponse x = r;
    x.w = Eigen::MatrixXd::Zero(eq.extra_states(), r.points()), x.wd = x.w;
    SCOPED_TRACE(std::string(inflow ? "inflow states" : "") + (airfoil ? " airfoil states" : ""));
    compare_exponents(eq, f, x);
  }
}

}  // namespace imra::solve
