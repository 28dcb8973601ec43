#pragma once
// Element matrices of the rotating blade linearised about the undeformed
// state at geometric pitch theta_G(x) = pitch + twist(x)
// (doc/theory/rotating-beam-element.md):
//   mass        T  = 1/2 int [ m (vdot^2 + wdot^2) + 2 m e_g phidot (wdot cos - vdot sin) + m k_m^2 phidot^2
//                             + m k_m2^2 adot^2 + m k_m1^2 bdot^2 ],  a = v' cos + w' sin, b = w' cos - v' sin
//   elastic     U  = 1/2 int [ K_vv v''^2 + 2 K_vw v'' w'' + K_ww w''^2 + GJ phi'^2 ]
//   rotational  Ur = 1/2 int [ T (v'^2 + w'^2) - m v^2 + 2 m e_g sin v phi
//                             + m (k_m2^2 - k_m1^2) cos 2theta phi^2 + 2 m e_g x phi (w' cos - v' sin)
//                             - m (k_m2^2 sin^2 + k_m1^2 cos^2) w'^2 ]
// The rotational part is per Omega^2 (nondimensional Omega = 1), so that a
// rotor speed ratio r scales it by r^2.
#include <Eigen/Dense>
#include <functional>

#include "fem/blade_mesh.hpp"
#include "fem/centrifugal_tension.hpp"
#include "fem/element_quadrature.hpp"
#include "model/rotor_model.hpp"

namespace imra::fem {

using ElementMatrix = Eigen::Matrix<double, kElementDofs, kElementDofs>;

struct ElementMatrices {
  ElementMatrix mass = ElementMatrix::Zero();
  ElementMatrix elastic = ElementMatrix::Zero();
  // Per Omega^2: tension = the T (v'^2 + w'^2) part (it belongs to the structural
  // operator, Eq. 53); inertial = lag softening, propeller moment, c.g. couplings
  // (they come from the inertia operator). rotational = tension + inertial.
  ElementMatrix tension = ElementMatrix::Zero();
  ElementMatrix inertial = ElementMatrix::Zero();
  ElementMatrix rotational() const { return tension + inertial; }
};


// `tension(x)`: the tension per Omega^2 (the centrifugal integral of Eq. 53, or
// the axial prestress of an extensible blade).
using TensionField = std::function<double(double)>;

ElementMatrices beam_element_matrices(const model::RotorModel& rotor, const TensionField& tension, double x0,
                                      double x1, double pitch);

// The axial degree of freedom (Hermite cubic u: u1, u1', u2, u2'):
//   T = 1/2 int m udot^2,  U = 1/2 int EA u'^2,  per Omega^2: -1/2 int m u^2 (centrifugal
//   softening of the axial motion) and the centrifugal load int m x N (x measured from the
//   rotation axis), concentrated masses included.
struct AxialElementMatrices {
  Eigen::Matrix4d mass = Eigen::Matrix4d::Zero(), elastic = Eigen::Matrix4d::Zero(), inertial = Eigen::Matrix4d::Zero();
  Eigen::Vector4d load = Eigen::Vector4d::Zero();
};
AxialElementMatrices axial_element_matrices(const model::RotorModel& rotor, double x0, double x1);

}  // namespace imra::fem
