#pragma once
// Dynamic stall of an airfoil section, Leishman-Beddoes form (J. G. Leishman and T. S. Beddoes,
// "A semi-empirical model for dynamic stall", J. American Helicopter Society 34(3), 1989), in
// continuous state-space form driven by the static airfoil data (doc/theory/unsteady-airfoil.md).
// Time is the distance s travelled in semichords (ds = U dt / b). States:
//   x1, x2  attached-flow lag states (aero/indicial_lift.hpp): alpha_e, c_n^C = c_na alpha_e
//   cnp     c_n^C through the leading-edge pressure lag T_p:      cnp' = (c_n^C - cnp) / T_p
//   f       the trailing-edge separation point, lagged by T_f:    f'   = (f_s(cnp / c_na) - f) / T_f
//   cnv     the vortex lift: fed by the lift the separation removes, c_v = c_n^C (1 - K_N(f)),
//           cnv' = c_v' - cnv / T_v while the vortex is on the chord (|cnp| > c_n1, tau_v <= T_vl),
//           cnv' = -2 cnv / T_v after it has left it or below the critical c_n1
//   tau_v   the vortex time: tau_v' = 1 while |cnp| > c_n1; reset to 0 when |cnp| falls below c_n1
//           (the one discrete event: dynamic_stall_event)
// with Kirchhoff's flat-plate law K_N(f) = ((1 + sqrt f) / 2)^2 and the static separation point
// f_s(alpha) that makes c_na alpha K_N(f_s) the static normal force of the airfoil (the inverse of
// Kirchhoff's law). Outputs: c_n = c_n^C K_N(f) + cnv, the chord force c_c = eta c_na alpha_e^2 sqrt f,
// the moment about the quarter chord c_m = c_m0 + (K0 + K1 (1 - f) + K2 sin(pi f^m)) c_n^C - x_v cnv
// with the vortex centre of pressure x_v = 0.25 (1 - cos(pi tau_v / T_vl)).
// With an airfoil that does not stall (f_s = 1 everywhere) the model is exactly the attached-flow
// indicial model: f stays 1, c_v and cnv stay 0.
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "aero/indicial_lift.hpp"

namespace imra::aero {

struct DynamicStallParameters {
  IndicialCoefficients indicial;
  double cn_alpha = 2 * std::numbers::pi;  // normal-force slope, per rad
  double Tp = 1.7, Tf = 3.0, Tv = 6.0, Tvl = 7.0;  // time constants, semichords
  double cn1 = 1.31;                        // critical normal force: leading-edge separation
  double eta = 0.95;                        // chord-force recovery factor
  double cm0 = 0.0, K0 = 0.0, K1 = -0.135, K2 = 0.04, m = 2.0;  // centre-of-pressure law
};

inline constexpr int kDynamicStallStates = 6;
enum DynamicStallState { kX1, kX2, kCnp, kF, kCnv, kTauV };
using DynamicStallVector = std::array<double, kDynamicStallStates>;

// The static normal-force curve c_n,s(alpha) of the airfoil (e.g. cl cos alpha + cd sin alpha from
// a C81 table) and, from it, the static separation point by inverting Kirchhoff's law:
//   f_s = (2 sqrt(c_n,s / (c_na alpha)) - 1)^2, limited to [0, 1] (1 where c_n,s >= c_na alpha).
using StaticNormalForce = std::function<double(double alpha)>;
inline double static_separation_point(const StaticNormalForce& cn_static, double cn_alpha, double alpha) {
  const double attached = cn_alpha * alpha;
  if (std::abs(attached) < 1e-12) return 1.0;
  const double ratio = cn_static(alpha) / attached;
  if (ratio >= 1.0) return 1.0;
  if (ratio <= 0.25) return 0.0;
  const double r = 2.0 * std::sqrt(ratio) - 1.0;
  return r * r;
}

inline double kirchhoff_factor(double f) {
  const double q = 0.5 * (1.0 + std::sqrt(std::max(f, 0.0)));
  return q * q;
}

struct DynamicStallLoads {
  double alpha_e = 0.0, cn_potential = 0.0;  // alpha_e and c_n^C
  double cn = 0.0, cc = 0.0, cm = 0.0;       // normal, chord (positive forward) and quarter-chord moment
  double cl(double alpha) const { return cn * std::cos(alpha) + cc * std::sin(alpha); }
};

inline DynamicStallLoads dynamic_stall_loads(const DynamicStallParameters& p, double alpha34, const DynamicStallVector& x) {
  DynamicStallLoads L;
  L.alpha_e = effective_angle_of_attack(p.indicial, alpha34, std::array<double, 2>{x[kX1], x[kX2]});
  L.cn_potential = p.cn_alpha * L.alpha_e;
  const double f = std::clamp(x[kF], 0.0, 1.0);
  L.cn = L.cn_potential * kirchhoff_factor(f) + x[kCnv];
  L.cc = p.eta * p.cn_alpha * L.alpha_e * L.alpha_e * std::sqrt(f);
  const double xv = 0.25 * (1.0 - std::cos(std::numbers::pi * std::min(x[kTauV], p.Tvl) / p.Tvl));
  L.cm = p.cm0 + (p.K0 + p.K1 * (1.0 - f) + p.K2 * std::sin(std::numbers::pi * std::pow(f, p.m))) * L.cn_potential -
         xv * x[kCnv];
  return L;
}

// dx/ds for the angle alpha_34 and its rate d alpha_34 / ds (incompressible: beta^2 = 1).
inline DynamicStallVector dynamic_stall_rates(const DynamicStallParameters& p, const StaticNormalForce& cn_static,
                                              double alpha34, double alpha34_rate, const DynamicStallVector& x) {
  DynamicStallVector r{};
  const std::array<double, 2> xa{x[kX1], x[kX2]};
  const auto ra = attached_flow_rates(p.indicial, alpha34, 1.0, 1.0, xa);
  r[kX1] = ra[0], r[kX2] = ra[1];
  const double ae = effective_angle_of_attack(p.indicial, alpha34, xa);
  const double ae_rate = (1.0 - p.indicial.A1 - p.indicial.A2) * alpha34_rate + ra[0] + ra[1];
  const double cnc = p.cn_alpha * ae;
  r[kCnp] = (cnc - x[kCnp]) / p.Tp;
  const double f = std::clamp(x[kF], 0.0, 1.0);
  r[kF] = (static_separation_point(cn_static, p.cn_alpha, x[kCnp] / p.cn_alpha) - x[kF]) / p.Tf;
  // c_v = c_n^C (1 - K_N(f)); its rate by the chain rule (dK_N/df = (1 + sqrt f) / (4 sqrt f)).
  const double KN = kirchhoff_factor(f);
  const double dKN = f > 1e-12 ? (1.0 + std::sqrt(f)) / (4.0 * std::sqrt(f)) : 0.0;
  const double cv_rate = p.cn_alpha * ae_rate * (1.0 - KN) - cnc * dKN * r[kF];
  const bool shedding = std::abs(x[kCnp]) > p.cn1;
  if (shedding && x[kTauV] <= p.Tvl)
    r[kCnv] = cv_rate - x[kCnv] / p.Tv;
  else
    r[kCnv] = -2.0 * x[kCnv] / p.Tv;
  r[kTauV] = shedding ? 1.0 : 0.0;
  return r;
}

// The discrete event after a step: the vortex time restarts when c_n' is below the critical value.
inline void dynamic_stall_event(const DynamicStallParameters& p, DynamicStallVector& x) {
  if (std::abs(x[kCnp]) <= p.cn1) x[kTauV] = 0.0;
}

// The states of steady flow at alpha_34 (no vortex).
inline DynamicStallVector steady_dynamic_stall_states(const DynamicStallParameters& p,
                                                      const StaticNormalForce& cn_static, double alpha34) {
  const auto xa = steady_attached_flow_states(p.indicial, alpha34);
  return {xa[0], xa[1], p.cn_alpha * alpha34, static_separation_point(cn_static, p.cn_alpha, alpha34), 0.0, 0.0};
}

// The centre-of-pressure constants K0, K1, K2 (m kept) fitted to static data, Leishman and
// Beddoes' procedure: at every angle of [alpha_min, alpha_max] (step 0.25 deg) where |c_n,s| > 0.05,
// (c_m,s - c_m0) / c_n,s = K0 + K1 (1 - f_s) + K2 sin(pi f_s^m) in the least-squares sense; c_m0 is
// the static moment at alpha = 0. Returns p with cm0, K0, K1, K2 replaced, and the largest moment
// residual |c_m,s - c_m,model| of the fit in `residual` (if given).
using StaticMoment = std::function<double(double alpha)>;
DynamicStallParameters fit_centre_of_pressure(DynamicStallParameters p, const StaticNormalForce& cn_static,
                                              const StaticMoment& cm_static, double alpha_min, double alpha_max,
                                              double* residual = nullptr);

// A pitching airfoil, alpha(s) = mean + amplitude sin(k s) (k = omega b / U; alpha at the
// three-quarter chord, no plunge), marched by classical RK4 with `steps` steps per cycle from the
// steady state at the mean angle; the last of `cycles` cycles is returned.
struct PitchingLoop {
  std::vector<double> alpha, cn, cm, cl;
};
PitchingLoop pitching_airfoil(const DynamicStallParameters& p, const StaticNormalForce& cn_static, double mean,
                              double amplitude, double k, int cycles = 6, int steps = 2000);

}  // namespace imra::aero
