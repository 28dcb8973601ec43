#include "fem/shape_functions.hpp"

namespace imra::fem {

HermiteValues hermite_cubic(double s, double l) {
  HermiteValues r;
  const double s2 = s * s, s3 = s2 * s;
  r.h = {1 - 3 * s2 + 2 * s3, l * (s - 2 * s2 + s3), 3 * s2 - 2 * s3, l * (-s2 + s3)};
  r.dh = {(-6 * s + 6 * s2) / l, 1 - 4 * s + 3 * s2, (6 * s - 6 * s2) / l, -2 * s + 3 * s2};
  r.d2h = {(-6 + 12 * s) / (l * l), (-4 + 6 * s) / l, (6 - 12 * s) / (l * l), (-2 + 6 * s) / l};
  return r;
}

QuadraticValues lagrange_quadratic(double s, double l) {
  QuadraticValues r;
  r.n = {(1 - s) * (1 - 2 * s), 4 * s * (1 - s), s * (2 * s - 1)};
  r.dn = {(-3 + 4 * s) / l, (4 - 8 * s) / l, (4 * s - 1) / l};
  return r;
}

}  // namespace imra::fem
