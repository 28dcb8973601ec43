#include "aero/inflow.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace imra::aero {

double Inflow::glauert_residual(double ct, double mu_x, double mu_y, double lambda, double lambda_i) {
  return lambda_i - ct / (2.0 * std::sqrt(mu_x * mu_x + mu_y * mu_y + lambda * lambda));
}

UniformInflow glauert_inflow(double ct, double mu, double alpha) {
  if (!(ct > 0)) throw std::invalid_argument("glauert_inflow: C_T must be > 0");
  if (!(mu >= 0)) throw std::invalid_argument("glauert_inflow: mu must be >= 0");
  UniformInflow out;
  const double mt = mu * std::tan(alpha);
  // start from the hover value at low speed, the high-speed value C_T / (2 mu) above
  const double hover = std::sqrt(ct / 2.0);
  double lambda = mt + (mu < hover ? hover : ct / (2.0 * mu));
  for (int it = 0; it < 50; ++it) {
    const double s = std::sqrt(mu * mu + lambda * lambda);
    const double f = Inflow::glauert_residual(ct, mu, 0.0, lambda, lambda - mt);
    out.residual_history.push_back(std::abs(f));
    out.iterations = it;
    if (std::abs(f) < 1e-15 * std::max(1.0, std::abs(lambda))) {
      out.converged = true;
      break;
    }
    const double df = 1.0 + ct * lambda / (2.0 * s * s * s);
    lambda -= f / df;
  }
  out.lambda = lambda;
  out.lambda_i = lambda - mt;
  return out;
}

DreesCoefficients drees_coefficients(double mu, double lambda) {
  DreesCoefficients k;
  k.wake_skew = std::atan2(mu, lambda);
  const double chi = k.wake_skew;
  if (std::abs(chi) < 1e-8) {
    k.kx = 0.0;  // limit chi -> 0 (hover): (1 - cos chi) / sin chi -> 0, mu^2 / sin chi -> 0
  } else {
    k.kx = 4.0 / 3.0 * (1.0 - std::cos(chi) - 1.8 * mu * mu) / std::sin(chi);
  }
  k.ky = -2.0 * mu;
  return k;
}

double blade_element_thrust_at_zero_inflow(const model::RotorModel& rotor, double theta0) {
  // Composite Simpson on each piece between property stations (the integrand is a
  // polynomial of degree <= 4 there for linear chord and twist: exact).
  std::vector<double> cuts = rotor.blade.breakpoints(rotor.root_offset, 1.0);
  cuts.push_back(rotor.root_offset);
  cuts.push_back(1.0);
  std::sort(cuts.begin(), cuts.end());
  auto f = [&](double x) {
    const model::SectionProperties p = rotor.blade.at(x);
    return p.chord * x * x * (theta0 + p.twist);
  };
  double sum = 0.0;
  for (size_t k = 1; k < cuts.size(); ++k) {
    const double a = cuts[k - 1], b = cuts[k];
    if (!(b > a)) continue;
    constexpr int n = 8;  // intervals, even
    const double h = (b - a) / n;
    double s = f(a) + f(b);
    for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
    sum += s * h / 3.0;
  }
  return rotor.n_blades * rotor.airfoil.lift_slope * sum / (2.0 * std::numbers::pi);
}

double drees_inflow(const DreesCoefficients& k, double l0, double r, double psi) {
  const Inflow i{0.0, l0, k.kx, k.ky};
  return i.at(r, std::cos(psi), std::sin(psi)) - i.lambda_free;
}

}  // namespace imra::aero
