#pragma once
// Exact generalised strains of the inextensional blade (fully implicit path):
// the curvatures kappa_y (lag, ~ v''), kappa_z (flap, ~ w''), the twist tau and
// its rate tau_x, in the principal triad of the deformed section (Euler angles
// lag, flap, torsion with theta_x = theta_G + phi; Eqs. 12-14 with the
// corrections of doc/theory/structure-coordinate-transformation.md).
//
// Inextensional: |r'| = 1, so 1 + u' = a = sqrt(1 - v'^2 - w'^2) and the
// Euler-angle rates simplify (derivation: doc/theory/structural-operator.md):
//   theta_y' = -w'' / L1,  theta_z' = (a v'' - v' u'') / L1^2,  L1^2 = 1 - w'^2
//   kappa_y = -theta_y' sin(theta_x) + theta_z' L1 cos(theta_x)
//   kappa_z = -theta_y' cos(theta_x) - theta_z' L1 sin(theta_x)
//   tau     = theta_x' + w' theta_z'
//   tau_x   = theta_x'' + w'' theta_z' + w' theta_z''
#include <array>
#include <cmath>

namespace imra::structure {

// Local kinematic variables at a blade point, in this order.
enum LocalVar : int { kVx = 0, kVxx, kVxxx, kWx, kWxx, kWxxx, kPhi, kPhix, kPhixx, kLocalVars };

template <typename S>
using LocalKinematics = std::array<S, kLocalVars>;

// Geometric pitch theta_G (collective + built-in twist) and its x-derivatives.
struct GeometricPitch {
  double theta = 0.0, theta_x = 0.0, theta_xx = 0.0;
};

template <typename S>
struct GeneralizedStrains {
  S kappa_y, kappa_z, tau, tau_x;
};

template <typename S>
GeneralizedStrains<S> exact_generalized_strains(const LocalKinematics<S>& e, const GeometricPitch& g) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const S& vx = e[kVx];
  const S& vxx = e[kVxx];
  const S& vxxx = e[kVxxx];
  const S& wx = e[kWx];
  const S& wxx = e[kWxx];
  const S& wxxx = e[kWxxx];
  const S a = sqrt(S(1.0) - vx * vx - wx * wx);
  const S uxx = -(vx * vxx + wx * wxx) / a;
  const S uxxx = -((vxx * vxx + vx * vxxx + wxx * wxx + wx * wxxx) * a - (vx * vxx + wx * wxx) * uxx) / (a * a);
  const S L1sq = S(1.0) - wx * wx;
  const S L1 = sqrt(L1sq);
  const S num = a * vxx - vx * uxx;
  const S tz = num / L1sq;
  const S ty = -wxx / L1;
  const S tzz = ((a * vxxx - vx * uxxx) * L1sq + S(2.0) * wx * wxx * num) / (L1sq * L1sq);
  const S thx = S(g.theta) + e[kPhi];
  const S sx = sin(thx), cx = cos(thx);
  GeneralizedStrains<S> r;
  r.kappa_y = -ty * sx + tz * L1 * cx;
  r.kappa_z = -ty * cx - tz * L1 * sx;
  r.tau = S(g.theta_x) + e[kPhix] + wx * tz;
  r.tau_x = S(g.theta_xx) + e[kPhixx] + wxx * tz + wx * tzz;
  return r;
}

}  // namespace imra::structure
