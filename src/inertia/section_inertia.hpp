#pragma once
// The implicit inertia operator at one blade section (doc/theory/inertia-operator.md).
//
// A point of the section is r = r0 + eta t2 + zeta t3 (Eq. 15, deformed_section.hpp).
// Its acceleration in the inertial frame, written in the rotating hub frame
// (Omega = 1 about z, constant), is
//   a = r'' + 2 k x r' + k x (k x r) = a0 + eta A2 + zeta A3,
//   a0 = r0'' + 2 k x r0' + k x (k x r0),  Ai = ti'' + 2 k x ti' + k x (k x ti).
// The section's mass moments about the elastic axis (int rho = m, int rho eta =
// m e_g, int rho zeta = 0, int rho eta^2 = m km2^2, int rho zeta^2 = m km1^2,
// int rho eta zeta = 0) give the virtual work of the inertia forces per unit length
//   dW = -[ m a0.dr0 + m e_g (a0.dt2 + A2.dr0) + m km2^2 A2.dt2 + m km1^2 A3.dt3 ],
// so the generalized inertia force of local variable z_k is dW/dz_k. The
// centrifugal force m x of the undeformed elastic axis acting through the
// foreshortening u is the work of the tension T of Eq. 53, already in the
// structural operator, so m x (e_x . dr0) is taken out here (not counted twice).
// Centrifugal, Coriolis and propeller-moment terms are not written anywhere: they
// are in the acceleration.
#include <array>

#include "ad/scalar_part.hpp"
#include "inertia/deformed_section.hpp"

namespace imra::inertia {

struct SectionInertia {
  double mass = 0.0;       // m / m0 (or a concentrated mass / (m0 R), weight 1)
  double eg = 0.0;         // centre of mass ahead of the elastic axis / R
  double km1_sq = 0.0;     // int rho zeta^2 / m  (/ R^2)
  double km2_sq = 0.0;     // int rho eta^2 / m
  double tension_x = 0.0;  // x of the centrifugal force already in the tension (Eq. 53)
};

template <typename T>
struct SectionLoads {
  std::array<T, kLocalVariables> generalized{};  // dW / dz_k
  Vec3<T> force{};                               // resultant force on the section (H)
  Vec3<T> moment{};                              // resultant moment about the hub centre (H)
};

// The derivatives of a section's loads with respect to the accelerations z''_l of the local
// variables (per unit length): the loads are linear in z'', so these depend on (z, z') only.
// generalized[k][l] = d(dW/dz_k)/dz''_l, force[l] and moment[l] = d(resultants)/dz''_l.
struct AccelerationJacobian {
  std::array<std::array<double, kLocalVariables>, kLocalVariables> generalized{};
  std::array<Vec3<double>, kLocalVariables> force{}, moment{};
};

template <typename T>
Vec3<T> inertial_acceleration(const Vec3<TimeJet<T>>& r) {
  const Vec3<T> p = value(r), v = rate(r), a = acceleration(r);
  return add(add(a, scale(2.0, spin(v))), spin(spin(p)));
}

// Inertia loads per unit length (to be multiplied by the quadrature weight).
template <typename T>
SectionLoads<T> section_inertia_loads(const SectionInertia& s, const DeformedSection<T>& d) {
  const Vec3<T> a0 = inertial_acceleration(d.r0);
  const Vec3<T> A2 = inertial_acceleration(d.t2);
  const Vec3<T> A3 = inertial_acceleration(d.t3);
  const double m = s.mass, meg = s.mass * s.eg, m22 = s.mass * s.km2_sq, m11 = s.mass * s.km1_sq;
  SectionLoads<T> L;
  // dW/dz_k = -[m a0.dr0_k + m e_g (a0.dt2_k + A2.dr0_k) + m km2^2 A2.dt2_k + m km1^2 A3.dt3_k],
  // grouped by the structure of the virtual displacements (kPositionVariables: dt = 0 and dr0 a
  // constant; kTriadVariables: dr0 = 0).
  const Vec3<T> F = add(scale(m, a0), scale(meg, A2));    // int rho a
  const Vec3<T> G = add(scale(meg, a0), scale(m22, A2));  // int rho eta a
  for (int k : kPositionVariables) {
    const Vec3<T>& e = d.dr0[k];
    L.generalized[k] = -(ad::scalar_part(e[0]) * F[0] + ad::scalar_part(e[1]) * F[1] + ad::scalar_part(e[2]) * F[2]);
  }
  for (int k : kTriadVariables) L.generalized[k] = -(dot(G, d.dt2[k]) + m11 * dot(A3, d.dt3[k]));
  // The tension's share (Eq. 53): m x along e_x through u.
  L.generalized[kU] -= m * s.tension_x;

  // Resultants: f = -int rho a, moment about the hub centre -int rho r x a.
  const Vec3<T> r0 = value(d.r0), t2 = value(d.t2), t3 = value(d.t3);
  L.force = scale(-1.0, F);
  Vec3<T> mom = add(scale(m, cross(r0, a0)), scale(meg, add(cross(r0, A2), cross(t2, a0))));
  mom = add(mom, add(scale(m22, cross(t2, A2)), scale(m11, cross(t3, A3))));
  L.moment = scale(-1.0, mom);
  return L;
}

// The inertia loads' acceleration Jacobian in closed form (doc/theory/inertia-operator.md,
// "The acceleration Jacobian"): r0'' = sum_l dr0_l z''_l + ..., ti'' = sum_l dti_l z''_l + ...
// (the rest independent of z''), so da0/dz''_l = dr0_l and dAi/dz''_l = dti_l, and
//   d(dW/dz_k)/dz''_l = -[m dr0_k.dr0_l + m e_g (dr0_k.dt2_l + dt2_k.dr0_l) + m km2^2 dt2_k.dt2_l
//                         + m km1^2 dt3_k.dt3_l]
// (minus the section's symmetric mass matrix in the local variables); the resultants likewise.
inline void add_inertia_acceleration_jacobian(const SectionInertia& s, const SectionGeometry& g,
                                              AccelerationJacobian& J) {
  const double m = s.mass, meg = s.mass * s.eg, m22 = s.mass * s.km2_sq, m11 = s.mass * s.km1_sq;
  for (int l = 0; l < kLocalVariables; ++l) {
    for (int k = 0; k < kLocalVariables; ++k)
      J.generalized[k][l] -= m * dot(g.dr0[k], g.dr0[l]) + meg * (dot(g.dr0[k], g.dt2[l]) + dot(g.dt2[k], g.dr0[l])) +
                             m22 * dot(g.dt2[k], g.dt2[l]) + m11 * dot(g.dt3[k], g.dt3[l]);
    const Vec3<double> f = add(scale(m, g.dr0[l]), scale(meg, g.dt2[l]));
    Vec3<double> mom = add(scale(m, cross(g.r0, g.dr0[l])), scale(meg, add(cross(g.r0, g.dt2[l]), cross(g.t2, g.dr0[l]))));
    mom = add(mom, add(scale(m22, cross(g.t2, g.dt2[l])), scale(m11, cross(g.t3, g.dt3[l]))));
    J.force[l] = sub(J.force[l], f);
    J.moment[l] = sub(J.moment[l], mom);
  }
}

}  // namespace imra::inertia
