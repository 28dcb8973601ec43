#pragma once
// A finite-state inflow model in the fixed (shaft) frame, the common form of Pitt–Peters
// (aero/dynamic_inflow.hpp) and Peters–He (aero/peters_he.hpp), nondimensional by Omega R, time psi:
//
//   M a' + L^-1 a = tau,                                                                     (1)
//
// K states a_j, each an inflow distribution with a radial shape and an azimuthal harmonic,
//   lambda_i(r, psi) = sum_j a_j phi_j(r) t_j(psi),   t_j = cos(m_j psi) or sin(m_j psi),      (2)
// driven by the blades' normal (thrust) loads through
//   tau_j = sum_q int_0^1 f_q(r) w_j(r) t_j(psi_q) dr,                                         (3)
// f_q the aerodynamic thrust of blade q per unit of nondimensional span r, per rho pi R^2 (Omega R)^2,
// at its azimuth psi_q (so that sum_q int f_q dr is C_T). phi_j and w_j are polynomials in r. Pitt–Peters is K = 3,
// phi = w = (1, r, r), m = (0, 1, 1): tau = (C_T, C_c, C_s). (doc/theory/dynamic-inflow.md,
// doc/theory/peters-he-inflow.md)
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace imra::aero {

// sum_k c_k r^k by Horner's rule (any scalar type).
template <typename T>
T evaluate_polynomial(const std::vector<double>& c, const T& r) {
  T v = T(0.0);
  for (auto k = c.size(); k-- > 0;) v = v * r + T(c[k]);
  return v;
}

struct InflowStateShape {
  int harmonic = 0;           // m_j
  bool sine = false;          // t_j = sin(m_j psi) (else cos)
  std::vector<double> shape;  // phi_j(r) = sum_k shape[k] r^k: the inflow of a unit state
  std::vector<double> drive;  // w_j(r) = sum_k drive[k] r^k: the weight of the thrust in tau_j
  std::string label;          // e.g. INFL0, INFL1C; Peters–He: "A0_1", "A1_2", "B1_2"
};

struct FiniteStateInflow {
  std::vector<InflowStateShape> states;
  Eigen::MatrixXd apparent_mass;  // M, K x K
  Eigen::MatrixXd gain_inverse;   // L^-1, K x K
  // true: tau from the blade's hub loads, thrust and aerodynamic hub moments (Pitt–Peters, whose drive
  // is the rotor's thrust and pitch and roll moments); false: the strip drive (3) with each strip's thrust
  // at its deformed position in the hub plane (Peters–He, whose drive is the disk's pressure).
  bool hub_loads_drive = false;
  int size() const { return static_cast<int>(states.size()); }
  std::vector<std::string> labels() const {
    std::vector<std::string> l;
    for (const InflowStateShape& s : states) l.push_back(s.label);
    return l;
  }
};

}  // namespace imra::aero
