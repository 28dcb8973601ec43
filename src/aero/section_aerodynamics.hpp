#pragma once
// The implicit aerodynamic operator at one blade section: quasi-steady strip
// theory (Greenberg's extension of Theodorsen's theory with the lift
// deficiency function C(k) = 1; doc/theory/aerodynamic-operator.md).
//
// Every velocity is computed numerically from the deformed blade
// (inertia/deformed_section.hpp): a point of the chord line at eta ahead of the
// elastic axis is r0 + eta t2, its inertial velocity in the hub frame is
// r' + k x r, and the air's velocity relative to it is W = V_air - (r' + k x r).
// In the deformed section frame the components W2 = W.t2 (chordwise, negative
// in normal flow) and W3 = W.t3 (normal) give the angle of attack at the 3/4
// chord point (the pitch-rate term of Greenberg's theory)
//   alpha = atan2(W3, -W2)          (|alpha| > 90 deg: reversed flow)
// and the circulatory loads per unit length at the aerodynamic centre
//   F = 1/2 rho c |W| [ cl (W3 t2 - W2 t3) + cd (W2 t2 + W3 t3) ],  M = 1/2 rho c^2 |W|^2 cm
// (lift normal to the relative wind, drag along it, both in the section plane;
// the spanwise component of W is ignored). The non-circulatory (apparent-mass)
// loads of the thin airfoil act at mid-chord (b = c/2):
//   N = pi rho b^2 d(W3_mid)/dt  along t3,   M = -pi rho b^2 (U b/2 alpha' + b^2/8 alpha''),
// with U = -W2 and alpha' the section's inertial pitch rate about t1.
#include <array>
#include <cmath>

#include "aero/airfoil_table.hpp"
#include "aero/inflow.hpp"
#include "inertia/deformed_section.hpp"
#include "inertia/section_inertia.hpp"
#include "inertia/section_tangent.hpp"
#include "model/rotor_model.hpp"

namespace imra::aero {

using inertia::Vec3;

// The air's motion relative to the hub, in the hub's non-rotating frame (x aft,
// y toward the advancing side, z up the shaft), per Omega R:
//   V_air = (mu_x, mu_y, -lambda(r, psi)),
// lambda from the rotor's Inflow (aero/inflow.hpp) at the radial position r of the point.
struct FreeStream {
  double mu_x = 0.0, mu_y = 0.0;
  Inflow inflow;  // lambda(r, psi), aero/inflow.hpp
};

struct SectionAerodynamics {
  double chord = 0.0;     // c / R
  double xa = 0.0;        // aerodynamic centre (quarter chord) ahead of the elastic axis / R
  bool lift = true;       // false outboard of the tip-loss radius B R
};

struct AirfoilModel {
  model::LinearAirfoil linear;
  const AirfoilTable* table = nullptr;  // C81 table (stall, compressibility); null: linear
  double tip_mach = 0.0;                // Omega R / speed of sound (tables only)
  bool noncirculatory = true;
  // Strip-theory variants (doc/theory/aerodynamic-operator.md, "Variants"):
  bool quarter_chord = false;  // angle of attack at the quarter chord (no pitch-rate term), not 3/4
  bool reverse_flow = true;    // false: alpha = atan(W3 / |W2|), the normal-flow lift continued
  bool radial_drag = false;    // the spanwise drag 1/2 rho c |W| cd W1 along t1
};

// The linear airfoil: cl = a alpha_e with alpha_e the angle measured from the
// edge the flow meets first (alpha - pi sgn alpha in reversed flow), cd = cd0,
// cm = cm0.
template <typename T>
AirfoilCoefficientsT<T> linear_coefficients(const model::LinearAirfoil& a, const T& alpha) {
  constexpr double pi = 3.14159265358979323846;
  const double av = ad::scalar_part(alpha);
  T ae = alpha;
  if (av > 0.5 * pi) ae = alpha - pi;
  else if (av < -0.5 * pi) ae = alpha + pi;
  return {a.lift_slope * ae, T(a.cd0), T(a.cm0)};
}

template <typename T>
struct PointVelocity {
  Vec3<T> w, w_rate;  // relative air velocity and its time derivative
};

// W and dW/dt at the chord point eta ahead of the elastic axis. The azimuth carries no
// derivative directions; the inflow at the moving point, lambda(r(t), psi(t)), takes its
// rate from a first-order dual in time.
template <typename T>
PointVelocity<T> relative_air_velocity(const inertia::DeformedSection<T>& d, double eta, const FreeStream& fs,
                                       const ad::TimeJet<T>& psi) {
  const double ps = ad::scalar_part(psi), cp = std::cos(ps), sp = std::sin(ps);
  // r = r0 + eta t2 with its rate and acceleration.
  const Vec3<T> p = inertia::add(inertia::value(d.r0), inertia::scale(eta, inertia::value(d.t2)));
  const Vec3<T> v = inertia::add(inertia::rate(d.r0), inertia::scale(eta, inertia::rate(d.t2)));
  const Vec3<T> a = inertia::add(inertia::acceleration(d.r0), inertia::scale(eta, inertia::acceleration(d.t2)));
  using D1 = ad::Dual<T, 1>;
  D1 r1(p[0]), c1{T(cp)}, s1{T(sp)};
  r1.v[0] = v[0], c1.v[0] = T(-sp), s1.v[0] = T(cp);
  const D1 lambda = fs.inflow.at(r1, c1, s1);
  // (mu_x, mu_y, -lambda) in the non-rotating frame -> rotating frame H, and its rate.
  const Vec3<T> air0{T(fs.mu_x * cp + fs.mu_y * sp), T(-fs.mu_x * sp + fs.mu_y * cp), -lambda.a};
  const Vec3<T> air1{T(-fs.mu_x * sp + fs.mu_y * cp), T(-fs.mu_x * cp - fs.mu_y * sp), -lambda.v[0]};
  PointVelocity<T> out;
  out.w = inertia::sub(air0, inertia::add(v, inertia::spin(p)));
  out.w_rate = inertia::sub(air1, inertia::add(a, inertia::spin(v)));
  return out;
}

// Aerodynamic loads per unit length: generalized forces dW/dz_k and the
// resultants (force, moment about the hub centre) in H.
// upwash_deficit: the attached-flow airfoil states' deficit delta of the normal velocity (per Omega R;
// doc/theory/unsteady-airfoil.md, "Coupling to the blade"): the coefficients are read at the effective
// angle alpha_e = atan2(W3 + delta, -W2) (the same reversed-flow convention as alpha); 0 is the
// quasi-steady operator itself. The lift stays normal to the relative wind W.
template <typename T>
inertia::SectionLoads<T> section_aerodynamic_loads(const SectionAerodynamics& s, const AirfoilModel& af,
                                                   double air_density, const inertia::DeformedSection<T>& d,
                                                   const FreeStream& fs, const ad::TimeJet<T>& psi,
                                                   double upwash_deficit = 0.0) {
  using inertia::add;
  using inertia::cross;
  using inertia::dot;
  using inertia::scale;
  using std::atan2;
  using std::sqrt;
  constexpr double pi = 3.14159265358979323846;
  const double c = s.chord, eta_ac = s.xa, eta_34 = af.quarter_chord ? s.xa : s.xa - 0.5 * c,
               eta_mid = s.xa - 0.25 * c;
  const Vec3<T> t1 = inertia::value(d.t1), t2 = inertia::value(d.t2), t3 = inertia::value(d.t3);

  // Circulatory loads from the 3/4-chord velocity.
  const PointVelocity<T> w34 = relative_air_velocity(d, eta_34, fs, psi);
  const T W2 = dot(w34.w, t2), W3 = dot(w34.w, t3);
  const T W = sqrt(W2 * W2 + W3 * W3);
  // Reversed flow neglected: the normal-flow angle continued, alpha = atan(W3 / |W2|), so that
  // the normal force is 1/2 rho a c (-W2) W3 (the classical U_T (U_T theta - U_P), U_T < 0 allowed).
  using std::abs;
  using std::atan;
  const T W3e = upwash_deficit != 0.0 ? T(W3 + upwash_deficit) : W3;  // the airfoil states' effective upwash
  const T alpha = af.reverse_flow ? atan2(W3e, -W2) : atan2(W3e, T(abs(W2)));
  AirfoilCoefficientsT<T> k;
  if (af.table) k = af.table->coefficients(alpha, T(W * af.tip_mach));
  else k = linear_coefficients(af.linear, alpha);
  if (!s.lift) k.cl = T(0.0);
  const T qw = 0.5 * air_density * c * W;  // 1/2 rho c |W|
  Vec3<T> force = add(scale(k.cl, add(scale(W3, t2), scale(-W2, t3))), scale(k.cd, add(scale(W2, t2), scale(W3, t3))));
  force = scale(qw, force);
  // Radial drag: the profile drag along the relative wind's spanwise component W1 = W.t1,
  // at the magnitude |W| of the section-plane flow (Johnson, Helicopter Theory, 5-2).
  if (af.radial_drag) force = add(force, scale(qw * k.cd * dot(w34.w, t1), t1));
  T moment = qw * W * c * k.cm;  // about t1 at the aerodynamic centre

  // Non-circulatory loads at mid-chord.
  T normal_nc(0.0);
  if (af.noncirculatory) {
    const double b = 0.5 * c, mass = pi * air_density * b * b;
    const PointVelocity<T> wm = relative_air_velocity(d, eta_mid, fs, psi);
    const T W3m_rate = dot(wm.w_rate, t3) + dot(wm.w, inertia::rate(d.t3));
    const Vec3<T> t2r = inertia::rate(d.t2), t2a = inertia::acceleration(d.t2), t3r = inertia::rate(d.t3);
    const Vec3<T> om2 = add(t2r, inertia::spin(t2));  // inertial rate of t2
    const T pitch_rate = dot(om2, t3);
    const T pitch_acc = dot(add(t2a, inertia::spin(t2r)), t3) + dot(om2, t3r);
    const T U = -dot(wm.w, t2);
    normal_nc = mass * W3m_rate;
    moment += -mass * (U * (0.5 * b) * pitch_rate + (b * b / 8.0) * pitch_acc);
  }

  // dW/dz_j = force.(dr0_j + eta_ac dt2_j) + N t3.(dr0_j + eta_mid dt2_j) + M t3.dt2_j, grouped by
  // the structure of the virtual displacements (inertia::kPositionVariables: dt2 = 0 and dr0 a
  // constant; kTriadVariables: dr0 = 0).
  inertia::SectionLoads<T> L;
  const Vec3<T> on_r0 = add(force, scale(normal_nc, t3));
  const Vec3<T> on_t2 = add(scale(eta_ac, force), scale(eta_mid * normal_nc + moment, t3));
  for (int j : inertia::kPositionVariables) {
    const Vec3<T>& e = d.dr0[j];
    L.generalized[j] =
        ad::scalar_part(e[0]) * on_r0[0] + ad::scalar_part(e[1]) * on_r0[1] + ad::scalar_part(e[2]) * on_r0[2];
  }
  for (int j : inertia::kTriadVariables) L.generalized[j] = dot(on_t2, d.dt2[j]);
  const Vec3<T> r0 = inertia::value(d.r0);
  const Vec3<T> r_ac = add(r0, scale(eta_ac, t2)), r_mid = add(r0, scale(eta_mid, t2));
  const Vec3<T> f_nc = scale(normal_nc, t3);
  L.force = add(force, f_nc);
  L.moment = add(add(cross(r_ac, force), cross(r_mid, f_nc)), scale(moment, t1));
  return L;
}

// The aerodynamic loads of section_aerodynamic_loads in doubles with their derivatives in the twelve
// local directions (z, z'), written out by the chain rule one direction at a time from the kinematics'
// tangents (inertia/section_tangent.hpp; doc/theory/blade-equations.md, "The local pass by tangents"):
// adds the loads to out (the order of inertia::SectionLoads: 6 generalized forces, force, moment) and
// their derivatives to D[r][dir]. The same formulas as section_aerodynamic_loads, term by term; the
// nonlinear scalar core (|W|, alpha, the airfoil's coefficients) is differentiated in its own
// arguments (W2, W3; alpha and the Mach number for the table) and chained.
inline void add_aerodynamic_loads_and_tangents(const SectionAerodynamics& s, const AirfoilModel& af,
                                               double air_density, const inertia::SectionKinematics& g,
                                               const inertia::KinematicsTangent* tangents, const FreeStream& fs,
                                               double psi, double upwash_deficit, double* out,
                                               double (*D)[inertia::kTangentDirections]) {
  using inertia::add;
  using inertia::cross;
  using inertia::dot;
  using inertia::scale;
  using inertia::spin;
  using inertia::sub;
  using V = Vec3<double>;
  constexpr int N = inertia::kTangentDirections;
  constexpr double pi = 3.14159265358979323846;
  const double c = s.chord, eta_ac = s.xa, eta_34 = af.quarter_chord ? s.xa : s.xa - 0.5 * c,
               eta_mid = s.xa - 0.25 * c;
  const V &t1 = g.t[0], &t2 = g.t[1], &t3 = g.t[2];
  const double cp = std::cos(psi), sp = std::sin(psi);
  // The relative air velocity at chord point eta (relative_air_velocity) and the inflow's partials:
  // lambda(r) with r = p[0], lambda' = lambda_r r' + lambda_psi, so dlambda'/dr' = lambda_r.
  struct Velocity {
    double eta, lam_r, lamd_r;
    V w, w_rate;
  };
  const auto velocity = [&](double eta) {
    Velocity u;
    u.eta = eta;
    const V p = add(g.r0, scale(eta, t2)), v = add(g.r0d, scale(eta, g.td[1])), a = add(g.r0dd, scale(eta, g.tdd[1]));
    using D1 = ad::Dual<double, 1>;
    using DD = ad::Dual<D1, 1>;  // outer: time; inner: d/dr
    DD r1{D1::variable(p[0], 0)}, c1{D1{cp}}, s1{D1{sp}};
    r1.v[0] = D1(v[0]), c1.v[0] = D1(-sp), s1.v[0] = D1(cp);
    const DD lambda = fs.inflow.at(r1, c1, s1);
    u.lam_r = lambda.a.v[0], u.lamd_r = lambda.v[0].v[0];
    const V air0{fs.mu_x * cp + fs.mu_y * sp, -fs.mu_x * sp + fs.mu_y * cp, -lambda.a.a};
    const V air1{-fs.mu_x * sp + fs.mu_y * cp, -fs.mu_x * cp - fs.mu_y * sp, -lambda.v[0].a};
    u.w = sub(air0, add(v, spin(p)));
    u.w_rate = sub(air1, add(a, spin(v)));
    return u;
  };
  // Its tangent in one direction.
  const auto velocity_tangent = [&](const Velocity& u, const inertia::KinematicsTangent& d, V& w, V& w_rate) {
    const V p = add(d.r0, scale(u.eta, d.t[1])), v = add(d.r0d, scale(u.eta, d.td[1])), a = scale(u.eta, d.tdd[1]);
    const double lam = u.lam_r * p[0], lamd = u.lamd_r * p[0] + u.lam_r * v[0];
    w = sub(V{0.0, 0.0, -lam}, add(v, spin(p)));
    w_rate = sub(V{0.0, 0.0, -lamd}, add(a, spin(v)));
  };

  // Circulatory loads from the 3/4-chord velocity.
  const Velocity w34 = velocity(eta_34);
  const double W2 = dot(w34.w, t2), W3 = dot(w34.w, t3);
  const double W = std::sqrt(W2 * W2 + W3 * W3);
  const double W3e = upwash_deficit != 0.0 ? W3 + upwash_deficit : W3;
  const double ax = af.reverse_flow ? -W2 : std::abs(W2);
  const double alpha = std::atan2(W3e, ax);
  // The coefficients with their partials in (alpha, Mach).
  using G2 = ad::Gradient<2>;
  AirfoilCoefficientsT<G2> k;
  if (af.table) k = af.table->coefficients(G2::variable(alpha, 0), G2::variable(W * af.tip_mach, 1));
  else k = linear_coefficients(af.linear, G2::variable(alpha, 0));
  if (!s.lift) k.cl = G2(0.0);
  const double cl = k.cl.a, cd = k.cd.a, cm = k.cm.a;
  const double qw = 0.5 * air_density * c * W;
  const V fl = add(scale(W3, t2), scale(-W2, t3)), fd = add(scale(W2, t2), scale(W3, t3));
  V force = scale(qw, add(scale(cl, fl), scale(cd, fd)));
  const double W1 = af.radial_drag ? dot(w34.w, t1) : 0.0;
  if (af.radial_drag) force = add(force, scale(qw * cd * W1, t1));
  double moment = qw * W * c * cm;

  // Non-circulatory loads at mid-chord.
  const double b = 0.5 * c, mass = pi * air_density * b * b;
  Velocity wm{};
  double normal = 0.0, pitch_rate = 0.0, pitch_acc = 0.0, U = 0.0;
  V om2{}, t2acc{};
  if (af.noncirculatory) {
    wm = velocity(eta_mid);
    const double W3m_rate = dot(wm.w_rate, t3) + dot(wm.w, g.td[2]);
    om2 = add(g.td[1], spin(t2));
    t2acc = add(g.tdd[1], spin(g.td[1]));
    pitch_rate = dot(om2, t3);
    pitch_acc = dot(t2acc, t3) + dot(om2, g.td[2]);
    U = -dot(wm.w, t2);
    normal = mass * W3m_rate;
    moment += -mass * (U * (0.5 * b) * pitch_rate + (b * b / 8.0) * pitch_acc);
  }
  const V on_r0 = add(force, scale(normal, t3));
  const V on_t2 = add(scale(eta_ac, force), scale(eta_mid * normal + moment, t3));
  for (int j : inertia::kPositionVariables) out[j] += dot(g.dr0[j], on_r0);
  for (int j : inertia::kTriadVariables) out[j] += dot(on_t2, g.dt2[j]);
  const V r_ac = add(g.r0, scale(eta_ac, t2)), r_mid = add(g.r0, scale(eta_mid, t2)), f_nc = scale(normal, t3);
  const V F = add(force, f_nc), M = add(add(cross(r_ac, force), cross(r_mid, f_nc)), scale(moment, t1));
  for (int i = 0; i < 3; ++i) out[6 + i] += F[i], out[9 + i] += M[i];

  for (int j = 0; j < N; ++j) {
    const inertia::KinematicsTangent& d = tangents[j];
    V w, w_rate;
    velocity_tangent(w34, d, w, w_rate);
    const double W2j = dot(w, t2) + dot(w34.w, d.t[1]), W3j = dot(w, t3) + dot(w34.w, d.t[2]);
    const double Wj = (W2 * W2j + W3 * W3j) / W;
    const double axj = af.reverse_flow ? -W2j : (W2 < 0.0 ? -W2j : W2j);
    const double alphaj = (ax * W3j - W3e * axj) / (ax * ax + W3e * W3e);
    const double Mj = af.tip_mach * Wj;
    const double clj = k.cl.v[0] * alphaj + k.cl.v[1] * Mj, cdj = k.cd.v[0] * alphaj + k.cd.v[1] * Mj,
                 cmj = k.cm.v[0] * alphaj + k.cm.v[1] * Mj;
    const double qwj = 0.5 * air_density * c * Wj;
    const V flj = add(add(scale(W3j, t2), scale(W3, d.t[1])), add(scale(-W2j, t3), scale(-W2, d.t[2])));
    const V fdj = add(add(scale(W2j, t2), scale(W2, d.t[1])), add(scale(W3j, t3), scale(W3, d.t[2])));
    V forcej = add(scale(qwj, add(scale(cl, fl), scale(cd, fd))),
                   scale(qw, add(add(scale(clj, fl), scale(cl, flj)), add(scale(cdj, fd), scale(cd, fdj)))));
    if (af.radial_drag) {
      const double W1j = dot(w, t1) + dot(w34.w, d.t[0]);
      const double r = qw * cd * W1, rj = qwj * cd * W1 + qw * cdj * W1 + qw * cd * W1j;
      forcej = add(forcej, add(scale(rj, t1), scale(r, d.t[0])));
    }
    double momentj = c * (qwj * W * cm + qw * Wj * cm + qw * W * cmj);
    double normalj = 0.0;
    if (af.noncirculatory) {
      velocity_tangent(wm, d, w, w_rate);
      const double W3m_ratej =
          dot(w_rate, t3) + dot(wm.w_rate, d.t[2]) + dot(w, g.td[2]) + dot(wm.w, d.td[2]);
      const V om2j = add(d.td[1], spin(d.t[1]));
      const double pitch_ratej = dot(om2j, t3) + dot(om2, d.t[2]);
      const double pitch_accj = dot(add(d.tdd[1], spin(d.td[1])), t3) + dot(t2acc, d.t[2]) + dot(om2j, g.td[2]) +
                                dot(om2, d.td[2]);
      const double Uj = -(dot(w, t2) + dot(wm.w, d.t[1]));
      normalj = mass * W3m_ratej;
      momentj += -mass * ((0.5 * b) * (Uj * pitch_rate + U * pitch_ratej) + (b * b / 8.0) * pitch_accj);
    }
    const V on_r0j = add(forcej, add(scale(normalj, t3), scale(normal, d.t[2])));
    const V on_t2j = add(scale(eta_ac, forcej),
                         add(scale(eta_mid * normalj + momentj, t3), scale(eta_mid * normal + moment, d.t[2])));
    for (int q : inertia::kPositionVariables) D[q][j] += dot(g.dr0[q], on_r0j);
    for (int q : inertia::kTriadVariables) D[q][j] += dot(on_t2j, g.dt2[q]) + dot(on_t2, d.dt2[q]);
    const V r_acj = add(d.r0, scale(eta_ac, d.t[1])), r_midj = add(d.r0, scale(eta_mid, d.t[1]));
    const V f_ncj = add(scale(normalj, t3), scale(normal, d.t[2]));
    const V Fj = add(forcej, f_ncj);
    const V Mj3 = add(add(add(cross(r_acj, force), cross(r_ac, forcej)), add(cross(r_midj, f_nc), cross(r_mid, f_ncj))),
                      add(scale(momentj, t1), scale(moment, d.t[0])));
    for (int i = 0; i < 3; ++i) D[6 + i][j] += Fj[i], D[9 + i][j] += Mj3[i];
  }
}

// What drives the attached-flow airfoil states of a station (doc/theory/unsteady-airfoil.md, "Coupling
// to the blade"): the rate d W3 / d psi of the normal velocity W3 = W.t3 at the angle-of-attack point (the
// same chord point as section_aerodynamic_loads), W3' = W'.t3 + W.t3', and the states' rate scale
// sigma = 2 |W| beta^2 / c (U / b in psi-time, beta^2 = 1 - M^2 at the local Mach number |W| MTIP).
template <typename T>
struct AirfoilStateDrive {
  T upwash_rate, rate_scale;
};
inline constexpr double kAirfoilStateMachLimit = 0.95;  // beta^2 is held at 1 - 0.95^2 above it
template <typename T>
AirfoilStateDrive<T> airfoil_state_drive(const SectionAerodynamics& s, const AirfoilModel& af,
                                         const inertia::DeformedSection<T>& d, const FreeStream& fs,
                                         const ad::TimeJet<T>& psi) {
  using inertia::dot;
  using std::sqrt;
  const double c = s.chord, eta_34 = af.quarter_chord ? s.xa : s.xa - 0.5 * c;
  const Vec3<T> t2 = inertia::value(d.t2), t3 = inertia::value(d.t3);
  const PointVelocity<T> w34 = relative_air_velocity(d, eta_34, fs, psi);
  const T W2 = dot(w34.w, t2), W3 = dot(w34.w, t3);
  AirfoilStateDrive<T> out;
  out.upwash_rate = dot(w34.w_rate, t3) + dot(w34.w, inertia::rate(d.t3));
  const T W = sqrt(W2 * W2 + W3 * W3);
  T beta2(1.0);
  if (af.tip_mach > 0.0) {
    const T M = W * af.tip_mach;
    beta2 = ad::scalar_part(M) < kAirfoilStateMachLimit ? T(1.0 - M * M)
                                                         : T(1.0 - kAirfoilStateMachLimit * kAirfoilStateMachLimit);
  }
  out.rate_scale = (2.0 / c) * W * beta2;
  return out;
}

// The aerodynamic loads' acceleration Jacobian in closed form (doc/theory/aerodynamic-operator.md,
// "The acceleration Jacobian"): only the apparent-mass loads see z''. With b = c/2, mass =
// pi rho b^2 and the mid-chord point r0 + eta_mid t2,
//   dN/dz''_l = -mass (dr0_l + eta_mid dt2_l).t3,   dM/dz''_l = -mass b^2/8 dt2_l.t3,
// N along t3 at mid-chord and M about t1 (section_aerodynamic_loads).
inline void add_apparent_mass_acceleration_jacobian(const SectionAerodynamics& s, const AirfoilModel& af,
                                                    double air_density, const inertia::SectionGeometry& g,
                                                    inertia::AccelerationJacobian& J) {
  using inertia::add;
  using inertia::cross;
  using inertia::dot;
  using inertia::scale;
  if (!af.noncirculatory) return;
  constexpr double pi = 3.14159265358979323846;
  const double c = s.chord, eta_mid = s.xa - 0.25 * c, b = 0.5 * c, mass = pi * air_density * b * b;
  const Vec3<double> r_mid = add(g.r0, scale(eta_mid, g.t2)), arm = cross(r_mid, g.t3);
  for (int l = 0; l < inertia::kLocalVariables; ++l) {
    const double dN = -mass * dot(add(g.dr0[l], scale(eta_mid, g.dt2[l])), g.t3);
    const double dM = -mass * (b * b / 8.0) * dot(g.dt2[l], g.t3);
    for (int j = 0; j < inertia::kLocalVariables; ++j)
      J.generalized[j][l] += dN * dot(g.t3, add(g.dr0[j], scale(eta_mid, g.dt2[j]))) + dM * dot(g.t3, g.dt2[j]);
    J.force[l] = add(J.force[l], scale(dN, g.t3));
    J.moment[l] = add(J.moment[l], add(scale(dN, arm), scale(dM, g.t1)));
  }
}

}  // namespace imra::aero
