// The section inertia operator (inertia/section_inertia.hpp) through its public
// functions (deformed_section, section_inertia_loads) against rigid-body closed forms
// (doc/theory/inertia-operator.md): the centrifugal force of a rotating rod, the
// flapping and lagging of a rigid hinged blade (natural frequencies 1/rev and
// sqrt(3e / (2 (1 - e))) per rev), and the propeller moment of a pitched section.
#include "inertia/section_inertia.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "ad/time_jet.hpp"
#include "fem/gauss_quadrature.hpp"
#include "structure/coordinate_transformation.hpp"

namespace imra::inertia {
namespace {

using J = TimeJet<double>;
J jet(double value, double rate = 0.0, double acceleration = 0.0) { return ad::time_jet(value, rate, acceleration); }

// Local variables (v, v', w, w', phi, u) as jets; all zero unless set.
struct Motion {
  std::array<J, kLocalVariables> z{jet(0), jet(0), jet(0), jet(0), jet(0), jet(0)};
};

// The generalized inertia force of a rigid rotation q about a hinge: sum_k Q_k dz_k/dq.
double along(const SectionLoads<double>& L, const std::array<double, kLocalVariables>& dz_dq) {
  double s = 0.0;
  for (int k = 0; k < kLocalVariables; ++k) s += L.generalized[k] * dz_dq[k];
  return s;
}

TEST(SectionInertia, ClosedFormTriadIsTheStructuralTransformation) {
  // deformed_triad's closed form against the Euler-angle transformation [S] of the structural
  // operator (u' = sqrt(1 - v'^2 - w'^2) - 1), rows mapped through the preconed blade triad.
  const BladeFrame f(0.05, 0.04);
  for (int i = 0; i < 40; ++i) {
    const double vx = 0.3 * std::sin(1.3 * i), wx = -0.25 * std::cos(0.7 * i + 0.2), th = 2.0 * std::sin(0.37 * i + 1.0);
    const auto t = deformed_triad<double>(f, vx, wx, th);
    structure::AxisKinematics<double> k;
    k.u_x = std::sqrt(1.0 - vx * vx - wx * wx) - 1.0, k.v_x = vx, k.w_x = wx, k.phi = th;
    const structure::Matrix3<double> S = structure::coordinate_transformation(k);
    for (int r = 0; r < 3; ++r) {
      const Vec3<double> e = f.to_hub(S(r, 0), S(r, 1), S(r, 2));
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(t[r][c], e[c], 2e-15) << "row " << r << " point " << i;
    }
  }
}

TEST(SectionInertia, RotatingRodCarriesItsCentrifugalForce) {
  // Undeformed, Omega = 1: a0 = k x (k x r0) = (-x, 0, 0); the force on the section is m x outward.
  SectionInertia s;
  s.mass = 1.3;
  const BladeFrame f(0.0, 0.0);
  const Motion m;
  double tension_at_root = 0.0;
  const auto gl = fem::gauss_legendre(4);
  for (size_t i = 0; i < gl.points.size(); ++i) {
    const double x = gl.points[i];
    const SectionLoads<double> L = section_inertia_loads(s, deformed_section(f, x, m.z, jet(0.0)));
    EXPECT_NEAR(L.force[0], 1.3 * x, 1e-14);
    EXPECT_NEAR(L.force[1], 0.0, 1e-14);
    EXPECT_NEAR(L.force[2], 0.0, 1e-14);
    EXPECT_NEAR(L.generalized[kU], 1.3 * x, 1e-14);  // its work through the axial displacement
    for (int k : {kV, kVx, kW, kWx, kPhi}) EXPECT_NEAR(L.generalized[k], 0.0, 1e-14);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(L.moment[c], 0.0, 1e-14);  // a radial force through the hub
    tension_at_root += gl.weights[i] * L.force[0];
  }
  EXPECT_NEAR(tension_at_root, 1.3 / 2.0, 1e-14);  // int_0^1 m x dx
  // With the tension's share given (Eq. 53: the structural operator carries m x through u), none is left.
  s.tension_x = 0.7;
  const SectionLoads<double> L = section_inertia_loads(s, deformed_section(f, 0.7, m.z, jet(0.0)));
  EXPECT_NEAR(L.generalized[kU], 0.0, 1e-14);
}

// A rigid blade flapped by beta about a hinge on the shaft: r0 = x (cos b, 0, sin b),
// u = x (cos b - 1), w = x sin b, w' = sin b. Per unit length the flap moment of the
// inertia and centrifugal forces is q = -m x^2 (b'' + sin b cos b): with q = 0 and small
// b, b'' + b = 0, the flap natural frequency of 1/rev.
Motion rigid_flap(double x, double b, double bd, double bdd) {
  const double c = std::cos(b), s = std::sin(b);
  Motion m;
  m.z[kU] = jet(x * (c - 1.0), -x * s * bd, -x * (c * bd * bd + s * bdd));
  m.z[kW] = jet(x * s, x * c * bd, x * (-s * bd * bd + c * bdd));
  m.z[kWx] = jet(s, c * bd, -s * bd * bd + c * bdd);
  return m;
}
std::array<double, kLocalVariables> flap_direction(double x, double b) {
  std::array<double, kLocalVariables> d{};
  d[kU] = -x * std::sin(b);
  d[kW] = x * std::cos(b);
  d[kWx] = std::cos(b);
  return d;
}

TEST(SectionInertia, RigidFlappingBladeHasTheClassicalFlapMoment) {
  SectionInertia s;
  s.mass = 0.9;
  const BladeFrame f(0.0, 0.0);
  for (double b : {0.0, 0.05, 0.3})
    for (double x : {0.2, 0.6, 1.0}) {
      const double bd = 0.4, bdd = -0.7;
      const SectionLoads<double> L = section_inertia_loads(s, deformed_section(f, x, rigid_flap(x, b, bd, bdd).z, jet(0.0)));
      const double q = -0.9 * x * x * (bdd + std::sin(b) * std::cos(b));
      EXPECT_NEAR(along(L, flap_direction(x, b)), q, 1e-13) << "beta " << b << " x " << x;
      // The same moment as the hub moment of the section's force (about -y, the flap axis).
      EXPECT_NEAR(-L.moment[1], q, 1e-13) << "beta " << b << " x " << x;
    }
}

TEST(SectionInertia, RigidFlappingBladeFlapsAtOnePerRev) {
  // nu^2 = (dQ/dbeta) / (dQ/dbeta'') at beta = 0, Q = int_0^1 q dx by quadrature.
  SectionInertia s;
  s.mass = 1.0;
  const BladeFrame f(0.0, 0.0);
  auto Q = [&](double b, double bdd) {
    double sum = 0.0;
    const auto gl = fem::gauss_legendre(4);
    for (size_t i = 0; i < gl.points.size(); ++i) {
      const double x = gl.points[i];
      const auto L = section_inertia_loads(s, deformed_section(f, x, rigid_flap(x, b, 0.0, bdd).z, jet(0.0)));
      sum += gl.weights[i] * along(L, flap_direction(x, b));
    }
    return sum;
  };
  const double h = 1e-6;
  const double k = -(Q(h, 0.0) - Q(-h, 0.0)) / (2 * h), inertia = -(Q(0.0, 1.0) - Q(0.0, -1.0)) / 2.0;
  EXPECT_NEAR(inertia, 1.0 / 3.0, 1e-12);  // int_0^1 m x^2 dx
  EXPECT_NEAR(k / inertia, 1.0, 1e-8);     // nu_beta = 1/rev
}

TEST(SectionInertia, RigidLaggingBladeWithHingeOffset) {
  // A rigid blade lagged by z about a hinge at e: r0 = (e + (x-e) cos z, (x-e) sin z, 0),
  // v = (x-e) sin z, v' = sin z, u = (x-e)(cos z - 1). Per unit length the lag moment is
  // q = -m (x-e) [(x-e) z'' + e sin z], so nu_zeta^2 = int m (x-e) e / int m (x-e)^2
  // = 3e / (2 (1-e)) for a uniform blade (Johnson, Helicopter Theory, 9-3).
  const double e = 0.1;
  SectionInertia s;
  s.mass = 1.0;
  const BladeFrame f(e, 0.0);
  auto q_at = [&](double x, double z, double zd, double zdd) {
    const double r = x - e, c = std::cos(z), sn = std::sin(z);
    Motion m;
    m.z[kU] = jet(r * (c - 1.0), -r * sn * zd, -r * (c * zd * zd + sn * zdd));
    m.z[kV] = jet(r * sn, r * c * zd, r * (-sn * zd * zd + c * zdd));
    m.z[kVx] = jet(sn, c * zd, -sn * zd * zd + c * zdd);
    std::array<double, kLocalVariables> d{};
    d[kU] = -r * sn, d[kV] = r * c, d[kVx] = c;
    return along(section_inertia_loads(s, deformed_section(f, x, m.z, jet(0.0))), d);
  };
  for (double z : {0.0, 0.1, -0.25})
    for (double x : {0.3, 1.0})
      EXPECT_NEAR(q_at(x, z, 0.3, -0.5), -(x - e) * ((x - e) * -0.5 + e * std::sin(z)), 1e-13) << z << " " << x;
  double k = 0.0, inertia = 0.0;
  const auto gl = fem::gauss_legendre(4);
  const double h = 1e-6;
  for (size_t i = 0; i < gl.points.size(); ++i) {
    const double x = e + (1.0 - e) * gl.points[i], w = (1.0 - e) * gl.weights[i];
    k -= w * (q_at(x, h, 0.0, 0.0) - q_at(x, -h, 0.0, 0.0)) / (2 * h);
    inertia -= w * (q_at(x, 0.0, 0.0, 1.0) - q_at(x, 0.0, 0.0, -1.0)) / 2.0;
  }
  EXPECT_NEAR(k / inertia, 1.5 * e / (1.0 - e), 1e-8);
}

TEST(SectionInertia, PitchedSectionFeelsThePropellerMoment) {
  // Torsion about the elastic axis at pitch theta: Q_phi = -m [(km1^2 + km2^2) theta''
  // + (km2^2 - km1^2) sin theta cos theta] (the propeller moment flattens the chord).
  SectionInertia s;
  s.mass = 1.1;
  s.km1_sq = 0.02 * 0.02;
  s.km2_sq = 0.06 * 0.06;
  const BladeFrame f(0.0, 0.0);
  for (double th : {0.0, 0.2, 0.6}) {
    Motion m;
    m.z[kPhi] = jet(0.05, 0.3, -0.8);
    const auto L = section_inertia_loads(s, deformed_section(f, 0.7, m.z, jet(th)));
    const double t = th + 0.05;
    EXPECT_NEAR(L.generalized[kPhi],
                -1.1 * ((s.km1_sq + s.km2_sq) * -0.8 + (s.km2_sq - s.km1_sq) * std::sin(t) * std::cos(t)), 1e-15)
        << th;
  }
}

}  // namespace
}  // namespace imra::inertia
