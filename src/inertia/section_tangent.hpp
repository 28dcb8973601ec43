#pragma once
// The deformed section in doubles with its derivatives in the twelve local directions (z, z'), one
// direction at a time: the kinematics' partials that a hand-derived chain rule of the section loads
// needs (doc/theory/blade-equations.md, "The local pass by tangents"), and the inertia loads with
// their 12 x 12 Jacobian d(loads)/d(z, z') written out by the product rule.
//
// The section's kinematics depend on the local variables in a fixed pattern: r0 is linear in the
// position variables (v, w, u) with the constant blade-triad vectors dr0_k, so r0' and r0'' are
// linear in their rates; the triad depends on c = (v', w', theta_G + phi) alone, its rates are
// t' = t_a c_a', t'' = t_a c_a'' + t_ab c_a' c_b', and so
//   dt/dc_a = t_a,  dt'/dc_a = t_ab c_b',  dt'/dc_a' = t_a,  dt''/dc_a' = 2 dt'/dc_a,
//   dt''/dc_a = t_ab c_b'' + t_abc c_b' c_c'  (from one TimeJet<Gradient<3>> evaluation over c),
// and the virtual displacements dt/dc_b have d(dt/dc_b)/dc_a = t_ab (one Dual<Gradient<3>, 3>
// evaluation). The accelerations z'' are plain numbers here: the loads' z'' columns are in closed form
// (section_inertia.hpp, "acceleration Jacobian").
#include <array>
#include <cmath>

#include "ad/gradient.hpp"
#include "ad/time_jet.hpp"
#include "inertia/deformed_section.hpp"
#include "inertia/section_inertia.hpp"

namespace imra::inertia {

inline constexpr int kTangentDirections = 2 * kLocalVariables;  // z then z'

// Which of (v', w', theta) a local variable turns (-1: none, a position variable).
inline constexpr int kTriadIndex[kLocalVariables] = {-1, 0, -1, 1, 2, -1};

// The section's kinematics in doubles and their partials (the names of DeformedSection).
struct SectionKinematics {
  Vec3<double> r0{}, r0d{}, r0dd{};
  std::array<Vec3<double>, 3> t{}, td{}, tdd{};        // t1, t2, t3 with their rates and accelerations
  std::array<Vec3<double>, kLocalVariables> dr0{}, dt2{}, dt3{};  // virtual displacements
  // Partials in c = (v', w', theta): [i][a] = d(t_i, t_i', t_i'')/dc_a, and [b][a] = d(dt/dc_b)/dc_a.
  Vec3<double> t_c[3][3]{}, td_c[3][3]{}, tdd_c[3][3]{};
  Vec3<double> dt2_c[3][3]{}, dt3_c[3][3]{};
};

// The derivatives of the kinematics in one local direction.
struct KinematicsTangent {
  Vec3<double> r0{}, r0d{};                      // r0'' does not depend on (z, z')
  std::array<Vec3<double>, 3> t{}, td{}, tdd{};
  std::array<Vec3<double>, kLocalVariables> dt2{}, dt3{};
  bool turns = false;                            // false: the triad's tangents are zero
};

// z, zd, zdd: the six local variables with their rates and accelerations; theta_G: pitch + twist
// (value, rate, acceleration).
inline SectionKinematics section_kinematics(const BladeFrame& f, double x, const double* z, const double* zd,
                                            const double* zdd, const double theta_G[3]) {
  SectionKinematics s;
  s.r0 = f.to_hub(x - f.root_offset + z[kU], z[kV], z[kW]);
  s.r0[0] += f.root_offset;
  s.r0d = f.to_hub(zd[kU], zd[kV], zd[kW]);
  s.r0dd = f.to_hub(zdd[kU], zdd[kV], zdd[kW]);
  for (int i = 0; i < 3; ++i) {
    s.dr0[kU][i] = f.ex[i];
    s.dr0[kV][i] = f.ey[i];
    s.dr0[kW][i] = f.ez[i];
  }
  const double c[3] = {z[kVx], z[kWx], theta_G[0] + z[kPhi]}, cd[3] = {zd[kVx], zd[kWx], theta_G[1] + zd[kPhi]},
               cdd[3] = {zdd[kVx], zdd[kWx], theta_G[2] + zdd[kPhi]};
  // The slopes' parts (t1, m, n) with their rates and partials in u = (v', w'): a TimeJet<Gradient<2>>
  // over u (values, rates, accelerations and their u-gradients) and a Dual<Gradient<2>, 2> (the
  // u-Hessians). Then the rotation by theta in closed form (doc/theory/blade-equations.md, "The local
  // pass by tangents"): with P_k = cos theta m^(k) + sin theta n^(k), Q_k = cos theta n^(k) - sin theta m^(k),
  //   t2 = P0, t2' = P1 + theta' Q0, t2'' = P2 + 2 theta' Q1 + theta'' Q0 - theta'^2 P0,
  //   t3 = Q0, t3' = Q1 - theta' P0, t3'' = Q2 - 2 theta' P1 - theta'' P0 - theta'^2 Q0,
  // the same in the u-partials, and d t2^(k)/dtheta = t3^(k), d t3^(k)/dtheta = -t2^(k).
  using G2 = ad::Gradient<2>;
  using J2 = TimeJet<G2>;
  const J2 ux = ad::time_jet<G2>(G2::variable(c[0], 0), G2(cd[0]), G2(cdd[0]));
  const J2 uy = ad::time_jet<G2>(G2::variable(c[1], 1), G2(cd[1]), G2(cdd[1]));
  const TriadParts<J2> pj = triad_parts(ux, uy);
  using H2 = ad::Dual<G2, 2>;
  const TriadParts<H2> ph = triad_parts(H2::variable(G2::variable(c[0], 0), 0), H2::variable(G2::variable(c[1], 1), 1));
  // [k][0] value of time order k, [k][1 + a] its u_a partial; blade-triad components.
  double T1[3][3][3], M[3][3][3], Nn[3][3][3];
  const J2* t1p[3] = {&pj.a, &ux, &uy};
  const J2* mp[3] = {&pj.m0, &pj.m1, nullptr};
  const J2* np[3] = {&pj.n0, &pj.n1, &pj.n2};
  const auto fill = [](const J2* q, double (*out)[3]) {
    const G2 zero(0.0);
    const G2* o[3] = {q ? &value(*q) : &zero, q ? &rate(*q) : &zero, q ? &acceleration(*q) : &zero};
    for (int k = 0; k < 3; ++k) out[k][0] = o[k]->a, out[k][1] = o[k]->v[0], out[k][2] = o[k]->v[1];
  };
  for (int j = 0; j < 3; ++j) {
    double a[3][3], b[3][3], e[3][3];
    fill(t1p[j], a), fill(mp[j], b), fill(np[j], e);
    for (int k = 0; k < 3; ++k)
      for (int l = 0; l < 3; ++l) T1[k][l][j] = a[k][l], M[k][l][j] = b[k][l], Nn[k][l][j] = e[k][l];
  }
  const double ct = std::cos(c[2]), st = std::sin(c[2]), w1 = cd[2], w2 = cdd[2];
  double P[3][3][3], Q[3][3][3];
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < 3; ++l)
      for (int j = 0; j < 3; ++j)
        P[k][l][j] = ct * M[k][l][j] + st * Nn[k][l][j], Q[k][l][j] = ct * Nn[k][l][j] - st * M[k][l][j];
  // t2^(k), t3^(k) (blade triad) for l = 0 (values) and l = 1, 2 (u-partials).
  double A2[3][3][3], A3[3][3][3];
  for (int l = 0; l < 3; ++l)
    for (int j = 0; j < 3; ++j) {
      A2[0][l][j] = P[0][l][j];
      A3[0][l][j] = Q[0][l][j];
      A2[1][l][j] = P[1][l][j] + w1 * Q[0][l][j];
      A3[1][l][j] = Q[1][l][j] - w1 * P[0][l][j];
      A2[2][l][j] = P[2][l][j] + 2.0 * w1 * Q[1][l][j] + w2 * Q[0][l][j] - w1 * w1 * P[0][l][j];
      A3[2][l][j] = Q[2][l][j] - 2.0 * w1 * P[1][l][j] - w2 * P[0][l][j] - w1 * w1 * Q[0][l][j];
    }
  const auto hub = [&f](const double* v) { return f.to_hub(v[0], v[1], v[2]); };
  std::array<Vec3<double>, 3>* out[3] = {&s.t, &s.td, &s.tdd};
  Vec3<double>(*out_c[3])[3] = {s.t_c, s.td_c, s.tdd_c};
  for (int k = 0; k < 3; ++k) {
    (*out[k])[0] = hub(T1[k][0]), (*out[k])[1] = hub(A2[k][0]), (*out[k])[2] = hub(A3[k][0]);
    for (int a = 0; a < 2; ++a) {
      out_c[k][0][a] = hub(T1[k][1 + a]), out_c[k][1][a] = hub(A2[k][1 + a]), out_c[k][2][a] = hub(A3[k][1 + a]);
    }
    out_c[k][0][2] = {0.0, 0.0, 0.0};
    out_c[k][1][2] = (*out[k])[2];
    out_c[k][2][2] = scale(-1.0, (*out[k])[1]);
  }
  // The virtual displacements dt/dc_b (b: v', w', theta) and their partials d2t/dc_b dc_a.
  for (int b = 0; b < 3; ++b) s.dt2[kTriadVariables[b]] = s.t_c[1][b], s.dt3[kTriadVariables[b]] = s.t_c[2][b];
  const H2* mh[3] = {&ph.m0, &ph.m1, nullptr};
  const H2* nh[3] = {&ph.n0, &ph.n1, &ph.n2};
  for (int b = 0; b < 2; ++b)
    for (int a = 0; a < 2; ++a) {
      double h2[3], h3[3];
      for (int j = 0; j < 3; ++j) {
        const double mab = mh[j] ? mh[j]->v[b].v[a] : 0.0, nab = nh[j]->v[b].v[a];
        h2[j] = ct * mab + st * nab, h3[j] = ct * nab - st * mab;
      }
      s.dt2_c[b][a] = hub(h2), s.dt3_c[b][a] = hub(h3);
    }
  for (int a = 0; a < 2; ++a) {
    // d2t2/du_a dtheta = dt3/du_a, d2t3/du_a dtheta = -dt2/du_a.
    s.dt2_c[a][2] = s.dt2_c[2][a] = s.t_c[2][a];
    s.dt3_c[a][2] = s.dt3_c[2][a] = scale(-1.0, s.t_c[1][a]);
  }
  s.dt2_c[2][2] = scale(-1.0, s.t[1]), s.dt3_c[2][2] = scale(-1.0, s.t[2]);
  return s;
}

// The tangent of direction `dir` (0..5: z_dir, 6..11: z'_(dir - 6)).
inline void kinematics_tangent(const SectionKinematics& s, int dir, KinematicsTangent& d) {
  d = KinematicsTangent{};
  const int k = dir % kLocalVariables;
  const bool of_rate = dir >= kLocalVariables;
  const int a = kTriadIndex[k];
  if (a < 0) {
    (of_rate ? d.r0d : d.r0) = s.dr0[k];
    return;
  }
  d.turns = true;
  for (int i = 0; i < 3; ++i) {
    if (of_rate) {
      d.td[i] = s.t_c[i][a];
      d.tdd[i] = scale(2.0, s.td_c[i][a]);
    } else {
      d.t[i] = s.t_c[i][a];
      d.td[i] = s.td_c[i][a];
      d.tdd[i] = s.tdd_c[i][a];
    }
  }
  if (!of_rate)
    for (int b = 0; b < 3; ++b) d.dt2[kTriadVariables[b]] = s.dt2_c[b][a], d.dt3[kTriadVariables[b]] = s.dt3_c[b][a];
}

// The DeformedSection<double> of the kinematics (the value routes' input: section_inertia_loads,
// aero::section_aerodynamic_loads).
inline DeformedSection<double> deformed_section_of(const SectionKinematics& s) {
  DeformedSection<double> d;
  const auto jet = [](const Vec3<double>& p, const Vec3<double>& v, const Vec3<double>& a) {
    Vec3<TimeJet<double>> r;
    for (int i = 0; i < 3; ++i) r[i] = ad::time_jet<double>(p[i], v[i], a[i]);
    return r;
  };
  d.r0 = jet(s.r0, s.r0d, s.r0dd);
  d.t1 = jet(s.t[0], s.td[0], s.tdd[0]);
  d.t2 = jet(s.t[1], s.td[1], s.tdd[1]);
  d.t3 = jet(s.t[2], s.td[2], s.tdd[2]);
  d.dr0 = s.dr0, d.dt2 = s.dt2, d.dt3 = s.dt3;
  return d;
}

// The plain geometry of the kinematics (the acceleration Jacobians' input, section_inertia.hpp).
inline SectionGeometry section_geometry(const SectionKinematics& s) {
  SectionGeometry g;
  g.r0 = s.r0, g.t1 = s.t[0], g.t2 = s.t[1], g.t3 = s.t[2];
  g.dr0 = s.dr0, g.dt2 = s.dt2, g.dt3 = s.dt3;
  return g;
}

// tangents[dir]: kinematics_tangent of each direction.
// out[0..5]: generalized forces, out[6..8] force, out[9..11] moment (section_inertia_loads); this adds
// the inertia loads to out and their derivatives to D (D[r][dir]).
inline void add_inertia_loads_and_tangents(const SectionInertia& p, const SectionKinematics& s,
                                           const KinematicsTangent* tangents, double* out,
                                           double (*D)[kTangentDirections]) {
  const auto inertial = [](const Vec3<double>& r, const Vec3<double>& v, const Vec3<double>& a) {
    return add(add(a, scale(2.0, spin(v))), spin(spin(r)));
  };
  const double m = p.mass, meg = p.mass * p.eg, m22 = p.mass * p.km2_sq, m11 = p.mass * p.km1_sq;
  const Vec3<double>&r0 = s.r0, &t2 = s.t[1], &t3 = s.t[2];
  const Vec3<double> a0 = inertial(s.r0, s.r0d, s.r0dd), A2 = inertial(s.t[1], s.td[1], s.tdd[1]),
                     A3 = inertial(s.t[2], s.td[2], s.tdd[2]);
  const Vec3<double> F = add(scale(m, a0), scale(meg, A2)), G = add(scale(meg, a0), scale(m22, A2));
  for (int k : kPositionVariables) out[k] -= dot(s.dr0[k], F);
  for (int k : kTriadVariables) out[k] -= dot(G, s.dt2[k]) + m11 * dot(A3, s.dt3[k]);
  out[kU] -= m * p.tension_x;
  Vec3<double> mom = add(scale(m, cross(r0, a0)), scale(meg, add(cross(r0, A2), cross(t2, a0))));
  mom = add(mom, add(scale(m22, cross(t2, A2)), scale(m11, cross(t3, A3))));
  for (int i = 0; i < 3; ++i) out[6 + i] -= F[i], out[9 + i] -= mom[i];
  for (int j = 0; j < kTangentDirections; ++j) {
    const KinematicsTangent& d = tangents[j];
    const Vec3<double> a0j = add(scale(2.0, spin(d.r0d)), spin(spin(d.r0)));
    const Vec3<double> A2j = inertial(d.t[1], d.td[1], d.tdd[1]), A3j = inertial(d.t[2], d.td[2], d.tdd[2]);
    const Vec3<double> Fj = add(scale(m, a0j), scale(meg, A2j)), Gj = add(scale(meg, a0j), scale(m22, A2j));
    for (int k : kPositionVariables) D[k][j] -= dot(s.dr0[k], Fj);
    for (int k : kTriadVariables)
      D[k][j] -= dot(Gj, s.dt2[k]) + dot(G, d.dt2[k]) + m11 * (dot(A3j, s.dt3[k]) + dot(A3, d.dt3[k]));
    Vec3<double> mj = add(scale(m, add(cross(d.r0, a0), cross(r0, a0j))),
                          scale(meg, add(add(cross(d.r0, A2), cross(r0, A2j)), add(cross(d.t[1], a0), cross(t2, a0j)))));
    mj = add(mj, add(scale(m22, add(cross(d.t[1], A2), cross(t2, A2j))), scale(m11, add(cross(d.t[2], A3), cross(t3, A3j)))));
    for (int i = 0; i < 3; ++i) D[6 + i][j] -= Fj[i], D[9 + i][j] -= mj[i];
  }
}

}  // namespace imra::inertia
