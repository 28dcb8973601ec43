// scalar_part.hpp -- the plain value of a scalar that may be a ceres::Jet.
//
// The structural modules are templated on the scalar type T (double or
// ceres::Jet<double, N>, possibly nested).  A few operations must choose a
// branch (the segment of an interpolation table, the sign of a strain); they
// choose it from the scalar part only, so that the derivative carried by a Jet
// is that of the selected branch.  Every such use is documented where it is made.
#pragma once

#include <ceres/jet.h>

namespace imra::structure {

inline double scalar_part(double x) { return x; }

template <typename T, int N>
double scalar_part(const ceres::Jet<T, N>& x) {
  return scalar_part(x.a);
}

}  // namespace imra::structure
