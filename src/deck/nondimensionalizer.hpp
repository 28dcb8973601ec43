#pragma once
// Divides SI values by the reference scales R, Omega, m0
// (doc/theory/nondimensionalization.md).
#include <cmath>
#include <string_view>

#include "deck/deck_checker.hpp"

namespace imra::deck {

struct Nondimensionalizer {
  double R = 1, W = 1, m0 = 1;
  double scale(Dimension d) const {
    switch (d) {
      case Dimension::None:
      case Dimension::Angle: return 1.0;
      case Dimension::Length: return R;
      case Dimension::Mass: return m0 * R;
      case Dimension::MassPerLength: return m0;
      case Dimension::MassInertia: return m0 * R * R * R;
      case Dimension::Force: return m0 * W * W * R * R;
      case Dimension::BendingStiffness: return m0 * W * W * R * R * R * R;
      case Dimension::RotationalSpring: return m0 * W * W * R * R * R;
      case Dimension::RotationalDamper: return m0 * W * R * R * R;
      case Dimension::AngularVelocity: return W;
      case Dimension::Density: return m0 / (R * R);
      case Dimension::Moment: return m0 * W * W * R * R * R;
      case Dimension::ForcePerLength: return m0 * W * W * R;
    }
    return 1.0;
  }
  // Errors go here when set: a value whose nondimensional form is not a finite number
  // (an overflow of the scales, or a scale that underflows to 0) is located and refused.
  Diagnostics* diag = nullptr;

  double operator()(const Card& c, std::string_view f) const {
    const double v = c.real(f) / scale(c[f].spec->dim);
    if (!std::isfinite(v) && diag && c.has(f))
      diag->error(c[f].where,
                  c.describe(f) + " = " + c.text(f) +
                      " is out of range: divided by its reference scale (R, Omega, m0) it is not a finite number",
                  c[f].width);
    return std::isfinite(v) ? v : 0.0;
  }
};

}  // namespace imra::deck
