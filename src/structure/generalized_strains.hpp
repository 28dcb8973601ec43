#pragma once
// Exact generalised strains of the blade (fully implicit path): the stretch
// L = |r'|, the curvatures kappa_y (lag, ~ v''), kappa_z (flap, ~ w''), the twist
// tau and its rate tau_x, in the principal triad of the deformed section (Euler
// angles lag, flap, torsion with theta_x = theta_G + phi; Eqs. 12-14 with the
// corrections of doc/theory/structure-coordinate-transformation.md). With
// a = 1 + u', L1^2 = a^2 + v'^2, L^2 = L1^2 + w'^2 (derivation:
// doc/theory/structural-operator.md):
//   theta_y' = (w' L1' - L1 w'') / L^2,   theta_z' = (a v'' - v' u'') / L1^2
//   kappa_y  = -theta_y' sin(theta_x) + theta_z' (L1/L) cos(theta_x)
//   kappa_z  = -theta_y' cos(theta_x) - theta_z' (L1/L) sin(theta_x)
//   tau      = theta_x' - theta_z' sin(theta_y),   sin(theta_y) = -w'/L
//   tau_x    = theta_x'' - theta_z'' sin(theta_y) - theta_z' (sin theta_y)'
// Inextensional blade: L = 1, so a = sqrt(1 - v'^2 - w'^2) and u'', u''' follow
// from the constraint; extensible: u', u'', u''' are the axial field's (a
// Hermite cubic, so that u'' is continuous).
#include <array>
#include <cmath>

namespace imra::structure {

// Local kinematic variables at a blade point, in this order.
enum LocalVar : int { kVx = 0, kVxx, kVxxx, kWx, kWxx, kWxxx, kPhi, kPhix, kPhixx, kUx, kUxx, kUxxx, kLocalVars };

template <typename S>
using LocalKinematics = std::array<S, kLocalVars>;

// Geometric pitch theta_G (collective + built-in twist) and its x-derivatives.
struct GeometricPitch {
  double theta = 0.0, theta_x = 0.0, theta_xx = 0.0;
};

template <typename S>
struct GeneralizedStrains {
  S kappa_y, kappa_z, tau, tau_x;
  S stretch = S(1.0);  // L = |r'| (1 for the inextensional blade)
};

template <typename S>
GeneralizedStrains<S> exact_generalized_strains(const LocalKinematics<S>& e, const GeometricPitch& g,
                                                bool extensible = false) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const S& vx = e[kVx];
  const S& vxx = e[kVxx];
  const S& vxxx = e[kVxxx];
  const S& wx = e[kWx];
  const S& wxx = e[kWxx];
  S a, uxx, uxxx;
  if (extensible) {
    a = S(1.0) + e[kUx];
    uxx = e[kUxx];
    uxxx = e[kUxxx];
  } else {
    a = sqrt(S(1.0) - vx * vx - wx * wx);
    uxx = -(vx * vxx + wx * wxx) / a;
    uxxx = -((vxx * vxx + vx * vxxx + wxx * wxx + wx * e[kWxxx]) * a - (vx * vxx + wx * wxx) * uxx) / (a * a);
  }
  const S L1sq = a * a + vx * vx;
  const S L1 = sqrt(L1sq);
  const S Lsq = L1sq + wx * wx;
  const S L = sqrt(Lsq);
  const S au = a * uxx + vx * vxx;  // (L1^2)' / 2
  const S L1x = au / L1;
  const S Lx = (au + wx * wxx) / L;
  const S num = a * vxx - vx * uxx;
  const S tz = num / L1sq;
  const S ty = (wx * L1x - L1 * wxx) / Lsq;
  const S tzz = ((a * vxxx - vx * uxxx) * L1sq - S(2.0) * au * num) / (L1sq * L1sq);
  const S sy = -wx / L;
  const S sy_x = -(wxx * L - wx * Lx) / Lsq;
  const S cy = L1 / L;
  const S thx = S(g.theta) + e[kPhi];
  const S sx = sin(thx), cx = cos(thx);
  GeneralizedStrains<S> r;
  r.kappa_y = -ty * sx + tz * cy * cx;
  r.kappa_z = -ty * cx - tz * cy * sx;
  r.tau = S(g.theta_x) + e[kPhix] - tz * sy;
  r.tau_x = S(g.theta_xx) + e[kPhixx] - tzz * sy - tz * sy_x;
  r.stretch = L;
  return r;
}

}  // namespace imra::structure
