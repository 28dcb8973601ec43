#pragma once
// A scalar that carries its first and second time derivatives (d/dpsi, the
// nondimensional time of the rotor): the hyper-dual number
//   z = z0 + z1 e1 + z1 e2 + z2 e1 e2,   e1^2 = e2^2 = 0,
// built as Dual<Dual<T, 1>, 1>. For any smooth f of several such scalars the
// e1 e2 part of f is sum_ij f_ij zdot_i zdot_j + sum_i f_i zddot_i = d2f/dt2,
// and the e1 part is df/dt (doc/theory/inertia-operator.md, "Time derivatives").
// The inertia and aerodynamic operators use it to get velocities and
// accelerations of any point of the deformed blade from q, qdot, qddot without
// writing them by hand.
#include "ad/dual_number.hpp"

namespace imra::ad {

template <typename T>
using TimeJet = Dual<Dual<T, 1>, 1>;

template <typename T>
TimeJet<T> time_jet(const T& value, const T& rate, const T& acceleration) {
  TimeJet<T> z;
  z.a.a = value;
  z.a.v[0] = rate;
  z.v[0].a = rate;
  z.v[0].v[0] = acceleration;
  return z;
}
template <typename T>
const T& value(const TimeJet<T>& z) {
  return z.a.a;
}
template <typename T>
const T& rate(const TimeJet<T>& z) {
  return z.a.v[0];
}
template <typename T>
const T& acceleration(const TimeJet<T>& z) {
  return z.v[0].v[0];
}

}  // namespace imra::ad
