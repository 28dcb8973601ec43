#include "model/rotor_model.hpp"

#include <numbers>

namespace imra::model {

namespace {
// Exact integral of f(x) = g(x) * x^k over the piecewise-linear property g, using
// Simpson's rule on each linear piece (exact for cubic integrands).
template <class G>
double piecewise_integral(const BladeProperties& b, double a, double z, G g) {
  std::vector<double> pts{a};
  for (double x : b.breakpoints(a, z)) pts.push_back(x);
  pts.push_back(z);
  double s = 0.0;
  for (size_t i = 1; i < pts.size(); ++i) {
    const double x0 = pts[i - 1], x1 = pts[i], xm = 0.5 * (x0 + x1);
    s += (x1 - x0) / 6.0 * (g(x0) + 4.0 * g(xm) + g(x1));
  }
  return s;
}
}  // namespace

double RotorModel::blade_inertia() const {
  double s = piecewise_integral(blade, root_offset, radius, [&](double x) { return blade.at(x).mass * x * x; });
  for (const auto& m : masses) s += m.mass * m.x * m.x;
  return s;
}

double RotorModel::blade_mass() const {
  double s = piecewise_integral(blade, root_offset, radius, [&](double x) { return blade.at(x).mass; });
  for (const auto& m : masses) s += m.mass;
  return s;
}

double RotorModel::lock_number() const {
  return air_density * airfoil.lift_slope * reference_chord() / blade_inertia();
}

double RotorModel::solidity() const { return n_blades * reference_chord() / std::numbers::pi; }

}  // namespace imra::model
