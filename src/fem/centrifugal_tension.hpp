#pragma once
// Centrifugal tension of the inextensional blade (Eq. 53 with p_x = m Omega^2 x):
//   T(x) = int_x^1 m(s) s ds + sum over concentrated masses outboard of x of M_c x_c
// (nondimensional: T / (m0 Omega^2 R^2)).
#include <vector>

#include "model/rotor_model.hpp"

namespace imra::fem {

class CentrifugalTension {
 public:
  explicit CentrifugalTension(const model::RotorModel& rotor);
  double operator()(double x) const;

 private:
  // Piecewise-linear mass: the stations clipped to the flexible span.
  std::vector<double> xs_, ms_;
  std::vector<double> tail_;  // tail_[i] = int_{xs_[i]}^{1} m s ds
  std::vector<model::ConcentratedMass> masses_;
};

}  // namespace imra::fem
