// test_fields.hpp -- smooth analytic displacement fields for the structure
// unit tests (test support only; not part of the library interface).
#pragma once

#include <cmath>

#include "structure/coordinate_transformation.hpp"

namespace imra::structure::test {

/// u = A^2 (0.3 sin 2x), v = A (0.9 sin 1.3x + 0.2 x^2), w = A (1.1 (1 - cos 1.7x) - 0.1 x),
/// phi = A (0.7 sin 2.1x + 0.3 x): the ordering u = O(A^2), v, w, phi = O(A).
struct SmoothField {
  explicit SmoothField(double amplitude) : A(amplitude) {}
  double A;

  double u_x(double x) const { return A * A * 0.6 * std::cos(2.0 * x); }
  double u_xx(double x) const { return -A * A * 1.2 * std::sin(2.0 * x); }
  double v_x(double x) const { return A * (0.9 * 1.3 * std::cos(1.3 * x) + 0.4 * x); }
  double v_xx(double x) const { return A * (-0.9 * 1.69 * std::sin(1.3 * x) + 0.4); }
  double w_x(double x) const { return A * (1.1 * 1.7 * std::sin(1.7 * x) - 0.1); }
  double w_xx(double x) const { return A * 1.1 * 2.89 * std::cos(1.7 * x); }
  double phi(double x) const { return A * (0.7 * std::sin(2.1 * x) + 0.3 * x); }
  double phi_x(double x) const { return A * (0.7 * 2.1 * std::cos(2.1 * x) + 0.3); }

  AxisKinematics<double> kinematics(double x) const {
    return {u_x(x), u_xx(x), v_x(x), v_xx(x), w_x(x), w_xx(x), phi(x), phi_x(x)};
  }
};

}  // namespace imra::structure::test
