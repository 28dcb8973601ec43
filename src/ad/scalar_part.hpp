// scalar_part.hpp -- the plain value of a scalar that may carry derivatives.
//
// The operators are templated on the scalar type: double, ceres::Jet<T, N>,
// ad::Dual<T, N> or ad::Gradient<N>, possibly nested. A few operations must
// choose a branch (the segment of an interpolation table, the sign of a strain,
// reversed flow); they choose it from the scalar part only, so that the
// derivative carried along is that of the selected branch. Every such use is
// documented where it is made.
#pragma once

#include <ceres/jet.h>

#include "ad/dual_number.hpp"
#include "ad/gradient.hpp"

namespace imra::ad {

inline double scalar_part(double x) { return x; }

template <typename T, int N>
double scalar_part(const ceres::Jet<T, N>& x) {
  return scalar_part(x.a);
}
template <typename T, int N>
double scalar_part(const Dual<T, N>& x) {
  return scalar_part(x.a);
}
template <int N>
double scalar_part(const Gradient<N>& x) {
  return x.a;
}

}  // namespace imra::ad
