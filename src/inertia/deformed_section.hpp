#pragma once
// Position of a generic point of the deformed blade (Celi 1992, Eq. 15) in the
// rotating hub frame H (x outward at the blade's azimuth, y in the direction of
// rotation, z up the shaft):
//   r(x, eta, zeta) = e i_H + (x - e + u) e_x + v e_y + w e_z + eta t2 + zeta t3
// with e the root offset, (e_x, e_y, e_z) the undeformed blade triad (precone
// beta_p about -y: e_x = (cos bp, 0, sin bp), e_z = (-sin bp, 0, cos bp)), and
// (t1, t2, t3) the deformed principal-axis triad, the rows of the exact
// transformation [S](u', v', w', theta_G + phi) of the structural operator
// (structure/coordinate_transformation.hpp) written in H. The blade is
// inextensional: u' = sqrt(1 - v'^2 - w'^2) - 1 makes the tangent a unit
// vector, and u is the foreshortening -1/2 int (v'^2 + w'^2) (doc/theory/inertia-operator.md).
//
// The local variables z = (v, v', w, w', phi, u) and theta_G are TimeJets, so
// r0, t2, t3 come with their time derivatives; the partial derivatives
// dr0/dz and dt_i/dz (the virtual displacements of the principle of virtual
// work) come from a second, first-order evaluation of the triad.
#include <array>
#include <cmath>
#include <type_traits>

#include "ad/compose.hpp"
#include "ad/gradient.hpp"
#include "ad/scalar_part.hpp"
#include "ad/time_jet.hpp"

namespace imra::inertia {

using ad::TimeJet;

enum LocalVariable { kV = 0, kVx = 1, kW = 2, kWx = 3, kPhi = 4, kU = 5 };
inline constexpr int kLocalVariables = 6;

template <typename S>
using Vec3 = std::array<S, 3>;

template <typename S>
S dot(const Vec3<S>& a, const Vec3<S>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
template <typename S>
Vec3<S> cross(const Vec3<S>& a, const Vec3<S>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
template <typename S>
Vec3<S> add(const Vec3<S>& a, const Vec3<S>& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
template <typename S>
Vec3<S> sub(const Vec3<S>& a, const Vec3<S>& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
template <typename S, typename F>
Vec3<S> scale(const F& s, const Vec3<S>& a) {
  return {s * a[0], s * a[1], s * a[2]};
}
// Omega x a with Omega = k (nondimensional rotor speed 1 about the shaft).
template <typename S>
Vec3<S> spin(const Vec3<S>& a) {
  return {-a[1], a[0], S(0.0)};
}

template <typename T>
Vec3<T> value(const Vec3<TimeJet<T>>& a) {
  return {value(a[0]), value(a[1]), value(a[2])};
}
template <typename T>
Vec3<T> rate(const Vec3<TimeJet<T>>& a) {
  return {rate(a[0]), rate(a[1]), rate(a[2])};
}
template <typename T>
Vec3<T> acceleration(const Vec3<TimeJet<T>>& a) {
  return {acceleration(a[0]), acceleration(a[1]), acceleration(a[2])};
}

// The undeformed blade triad in H (precone).
struct BladeFrame {
  double root_offset = 0.0;
  Vec3<double> ex{1, 0, 0}, ey{0, 1, 0}, ez{0, 0, 1};
  explicit BladeFrame(double e = 0.0, double precone = 0.0)
      : root_offset(e),
        ex{std::cos(precone), 0.0, std::sin(precone)},
        ey{0.0, 1.0, 0.0},
        ez{-std::sin(precone), 0.0, std::cos(precone)} {}
  // Components in the blade triad -> H. The precone turns about y, so e_y = (0, 1, 0) and e_x,
  // e_z have no y component: a e_x + b e_y + c e_z = (a ex0 + c ez0, b, a ex2 + c ez2).
  template <typename S>
  Vec3<S> to_hub(const S& a, const S& b, const S& c) const {
    return {a * ex[0] + c * ez[0], b, a * ex[2] + c * ez[2]};
  }
};

// The local variables that move the elastic-axis point (r0 is linear in them: dr0/dz_k is a
// constant blade-triad vector, dt/dz_k = 0) and those that turn the triad (dr0/dz_k = 0).
inline constexpr int kPositionVariables[3] = {kV, kW, kU};
inline constexpr int kTriadVariables[3] = {kVx, kWx, kPhi};

// The deformed section at one spanwise station: elastic-axis point and triad,
// each with value, rate and acceleration.
template <typename T>
struct DeformedSection {
  Vec3<TimeJet<T>> r0, t1, t2, t3;
  // Virtual displacements: d r0 / d z_k and d t_i / d z_k (k over LocalVariable).
  std::array<Vec3<T>, kLocalVariables> dr0{}, dt2{}, dt3{};
};

// The plain values of a deformed section's position, triad and virtual displacements (the
// scalar parts when T carries derivatives): what the loads' derivatives with respect to the
// accelerations need (section_inertia.hpp, "acceleration Jacobian").
struct SectionGeometry {
  Vec3<double> r0{}, t1{}, t2{}, t3{};
  std::array<Vec3<double>, kLocalVariables> dr0{}, dt2{}, dt3{};
};
template <typename T>
SectionGeometry section_geometry(const DeformedSection<T>& d) {
  SectionGeometry g;
  for (int i = 0; i < 3; ++i) {
    g.r0[i] = ad::scalar_part(value(d.r0[i]));
    g.t1[i] = ad::scalar_part(value(d.t1[i]));
    g.t2[i] = ad::scalar_part(value(d.t2[i]));
    g.t3[i] = ad::scalar_part(value(d.t3[i]));
    for (int k = 0; k < kLocalVariables; ++k) {
      g.dr0[k][i] = ad::scalar_part(d.dr0[k][i]);
      g.dt2[k][i] = ad::scalar_part(d.dt2[k][i]);
      g.dt3[k][i] = ad::scalar_part(d.dt3[k][i]);
    }
  }
  return g;
}

// The triad rows of [S](u'(v', w'), v', w', theta) in H, for any scalar S. On the inextensional
// blade the tangent (1 + u', v', w') is a unit vector, and [S] (doc/theory/inertia-operator.md,
// "The triad in closed form") reduces to
//   t1 = (a, v', w'),  t2 = cos theta m + sin theta n,  t3 = cos theta n - sin theta m,
//   a = sqrt(1 - v'^2 - w'^2),  L1 = sqrt(1 - w'^2),  m = (-v', a, 0) / L1,  n = (-w' a, -w' v', L1^2) / L1
// in the blade triad: few operations for the wide scalars of the derivatives.
// The parts that depend on the slopes (v', w') alone: t1 = (a, v', w'), m = (m0, m1, 0),
// n = (n0, n1, n2 = L1) in the blade triad (the rotation by theta is the caller's; also used by the
// tangents of inertia/section_tangent.hpp).
template <typename S>
struct TriadParts {
  S a, m0, m1, n0, n1, n2;
};
template <typename S>
TriadParts<S> triad_parts(const S& vx, const S& wx) {
  using std::sqrt;
  TriadParts<S> p;
  p.a = sqrt(S(1.0) - vx * vx - wx * wx);
  p.n2 = sqrt(S(1.0) - wx * wx);
  const S inv = S(1.0) / p.n2;
  p.m0 = -(vx * inv), p.m1 = p.a * inv;
  p.n0 = -(wx * p.m1), p.n1 = wx * p.m0;
  return p;
}
template <typename S>
std::array<Vec3<S>, 3> deformed_triad(const BladeFrame& f, const S& vx, const S& wx, const S& theta) {
  using std::cos;
  using std::sin;
  const TriadParts<S> p = triad_parts(vx, wx);
  const S ct = cos(theta), st = sin(theta);
  std::array<Vec3<S>, 3> t;
  t[0] = f.to_hub(p.a, vx, wx);
  t[1] = f.to_hub(ct * p.m0 + st * p.n0, ct * p.m1 + st * p.n1, st * p.n2);
  t[2] = f.to_hub(ct * p.n0 - st * p.m0, ct * p.n1 - st * p.m1, ct * p.n2);
  return t;
}

// True when none of the first m scalars carries a nonzero derivative.
template <int N>
bool carries_no_derivatives(const ad::Gradient<N>* x, int m) {
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < N; ++i)
      if (x[j].v[i] != 0.0) return false;
  return true;
}

// The triad depends on three local numbers only, c = (v', w', theta_G + phi). For a scalar T
// that carries derivatives (ad::Gradient over the local variables), the triad and its time
// derivatives are therefore evaluated in doubles with their partial derivatives in (c, c') (six
// numbers; nine with c'' when it carries derivatives), and the virtual displacements dt/dc_k with
// theirs in c, and T's derivatives follow by the chain rule (ad::compose): far cheaper than pushing
// the wide scalar through the square roots, sines and products (doc/theory/inertia-operator.md,
// "Derivatives of the triad by the chain rule").
// x: radial station of the undeformed elastic axis (from the rotation axis);
// z: the local variables as TimeJets; theta_G: pitch + built-in twist (TimeJet).
template <typename T>
DeformedSection<T> deformed_section(const BladeFrame& f, double x, const std::array<TimeJet<T>, kLocalVariables>& z,
                                    const TimeJet<T>& theta_G) {
  using J = TimeJet<T>;
  DeformedSection<T> s;
  const J along = J(x - f.root_offset) + z[kU];
  s.r0 = f.to_hub(along, z[kV], z[kW]);
  s.r0[0] += J(f.root_offset);

  // Virtual displacements: r0 is linear in (u, v, w) with the blade triad;
  // the triad depends on (v', w', phi) only.
  for (auto& d : s.dr0) d = {T(0.0), T(0.0), T(0.0)};
  for (auto& d : s.dt2) d = {T(0.0), T(0.0), T(0.0)};
  for (auto& d : s.dt3) d = {T(0.0), T(0.0), T(0.0)};
  for (int i = 0; i < 3; ++i) {
    s.dr0[kU][i] = T(f.ex[i]);
    s.dr0[kV][i] = T(f.ey[i]);
    s.dr0[kW][i] = T(f.ez[i]);
  }
  constexpr int slot[3] = {kVx, kWx, kPhi};
  const J th = theta_G + z[kPhi];
  if constexpr (std::is_same_v<T, double>) {
    const auto t = deformed_triad<J>(f, z[kVx], z[kWx], th);
    s.t1 = t[0], s.t2 = t[1], s.t3 = t[2];
    using D = ad::Dual<double, 3>;
    const auto td = deformed_triad<D>(f, D::variable(value(z[kVx]), 0), D::variable(value(z[kWx]), 1),
                                      D::variable(value(th), 2));
    for (int c = 0; c < 3; ++c)
      for (int i = 0; i < 3; ++i) {
        s.dt2[slot[c]][i] = td[1][i].v[c];
        s.dt3[slot[c]][i] = td[2][i].v[c];
      }
  } else {
    // c, c', c'' as T, and the triad in doubles with its partials in them.
    const T c[9] = {value(z[kVx]), value(z[kWx]), value(th), rate(z[kVx]), rate(z[kWx]), rate(th),
                    acceleration(z[kVx]), acceleration(z[kWx]), acceleration(th)};
    // With derivatives in c'' too (nine directions) or, when c'' carries none (the AD pass of a
    // linearization over z and z' only, the acceleration Jacobian being in closed form), in
    // (c, c') alone: t'' = t_kl c_k' c_l' + t_k c_k'' with c'' a plain number.
    const auto triad_by_chain_rule = [&](auto directions) {
      constexpr int M = decltype(directions)::value;
      using GM = ad::Gradient<M>;
      using JM = TimeJet<GM>;
      JM cj[3];
      for (int k = 0; k < 3; ++k)
        cj[k] = ad::time_jet<GM>(GM::variable(ad::scalar_part(c[k]), k), GM::variable(ad::scalar_part(c[3 + k]), 3 + k),
                                 M == 9 ? GM::variable(ad::scalar_part(c[6 + k]), (6 + k) % M) : GM(ad::scalar_part(c[6 + k])));
      const auto t = deformed_triad<JM>(f, cj[0], cj[1], cj[2]);
      Vec3<J>* out[3] = {&s.t1, &s.t2, &s.t3};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          (*out[i])[j] = ad::time_jet<T>(ad::compose(value(t[i][j]), c), ad::compose(rate(t[i][j]), c),
                                         ad::compose(acceleration(t[i][j]), c));
    };
    if (carries_no_derivatives(c + 6, 3)) triad_by_chain_rule(std::integral_constant<int, 6>{});
    else triad_by_chain_rule(std::integral_constant<int, 9>{});
    using G3 = ad::Gradient<3>;
    using D = ad::Dual<G3, 3>;
    D cd[3];
    for (int k = 0; k < 3; ++k) cd[k] = D::variable(G3::variable(ad::scalar_part(c[k]), k), k);
    const auto td = deformed_triad<D>(f, cd[0], cd[1], cd[2]);
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 3; ++i) {
        s.dt2[slot[k]][i] = ad::compose(td[1][i].v[k], c);
        s.dt3[slot[k]][i] = ad::compose(td[2][i].v[k], c);
      }
  }
  return s;
}

}  // namespace imra::inertia
