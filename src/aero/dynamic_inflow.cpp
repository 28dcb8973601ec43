#include "aero/dynamic_inflow.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace imra::aero {

double wake_skew(const DiskFlow& f) { return std::atan2(f.mu, f.lambda); }
double total_flow(const DiskFlow& f) { return std::hypot(f.mu, f.lambda); }
double mass_flow(const DiskFlow& f) {
  return (f.mu * f.mu + f.lambda * (f.lambda + f.lambda_i)) / total_flow(f);
}

// doc/theory/dynamic-inflow.md, "The apparent mass": the impermeable disk's added mass and inertia.
Eigen::Matrix3d pitt_peters_apparent_mass() {
  constexpr double pi = std::numbers::pi;
  return Eigen::Vector3d(8.0 / (3.0 * pi), 16.0 / (45.0 * pi), 16.0 / (45.0 * pi)).asDiagonal();
}

// doc/theory/dynamic-inflow.md, "The gain matrix with the wake skew" (Peters & HaQuang 1988).
Eigen::Matrix3d pitt_peters_gain_shape(double chi) {
  constexpr double pi = std::numbers::pi;
  const double c = std::cos(chi), t = std::tan(0.5 * chi), k = 15.0 * pi / 64.0 * t;
  Eigen::Matrix3d L;
  L << 0.5, -k, 0.0,                    //
      k, 4.0 * c / (1.0 + c), 0.0,      //
      0.0, 0.0, 4.0 / (1.0 + c);
  return L;
}

PittPeters pitt_peters(const DiskFlow& f) {
  PittPeters p;
  p.flow = f;
  p.VT = total_flow(f);
  if (!(p.VT > 0.0)) throw std::invalid_argument("Pitt-Peters inflow: no flow through the disk (mu = lambda = 0)");
  p.V = mass_flow(f);
  if (!(p.V > 0.0)) throw std::invalid_argument("Pitt-Peters inflow: the mass-flow parameter V must be > 0");
  p.chi = wake_skew(f);
  p.M = pitt_peters_apparent_mass();
  p.L = pitt_peters_gain_shape(p.chi) / p.V;
  p.L_inverse = p.L.inverse();
  return p;
}

std::vector<std::complex<double>> PittPeters::exponents() const {
  // M w' = -L^-1 w: w' = -(L M)^-1 w.
  const Eigen::Matrix3d A = -(L * M).inverse();
  const Eigen::EigenSolver<Eigen::Matrix3d> es(A);
  std::vector<std::complex<double>> e;
  for (int k = 0; k < 3; ++k) e.push_back(es.eigenvalues()[k]);
  std::sort(e.begin(), e.end(), [](const auto& a, const auto& b) {
    return a.real() != b.real() ? a.real() > b.real() : a.imag() > b.imag();
  });
  return e;
}

SteadyInflow steady_pitt_peters(double mu, double mu_z, const Eigen::Vector3d& C) {
  auto solve = [&](double l0) {
    const DiskFlow f{mu, mu_z + l0, l0};
    const double VT = total_flow(f), V = mass_flow(f);
    return Eigen::Vector3d(pitt_peters_gain_shape(wake_skew(f)) * Eigen::Vector3d(C[0] / VT, C[1] / V, C[2] / V));
  };
  // Start from momentum theory (hover sqrt(C_T / 2) or the high-speed C_T / (2 mu)).
  const double ct = std::max(C[0], 1e-12);
  double l0 = mu < std::sqrt(ct / 2) ? std::sqrt(ct / 2) : ct / (2 * mu);
  SteadyInflow out;
  for (int it = 1; it <= 60; ++it) {
    const double r = solve(l0)[0] - l0;
    out.iterations = it;
    out.residual = std::abs(r);
    if (out.residual <= 1e-15 * std::max(1.0, std::abs(l0))) {
      out.lambda = solve(l0);
      return out;
    }
    const double h = 1e-7 * std::max(std::abs(l0), 1e-6);
    const double slope = (solve(l0 + h)[0] - solve(l0 - h)[0]) / (2 * h) - 1.0;
    l0 -= r / slope;
  }
  throw std::runtime_error("steady Pitt-Peters inflow: Newton's method did not converge (residual " +
                           std::to_string(out.residual) + ")");
}

namespace {
struct SteadyFlow {
  double VT, V, k, c;
};
SteadyFlow steady_flow(double mu, double mu_z, double l0) {
  const DiskFlow f{mu, mu_z + l0, l0};
  SteadyFlow s{total_flow(f), 0.0, 0.0, 0.0};
  if (!(s.VT > 0.0)) throw std::invalid_argument("steady Pitt-Peters inflow: no flow through the disk (mu = lambda = 0)");
  s.V = mass_flow(f);
  if (!(s.V > 0.0)) throw std::invalid_argument("steady Pitt-Peters inflow: the mass-flow parameter V must be > 0");
  const double chi = wake_skew(f);
  s.k = 15.0 * std::numbers::pi / 64.0 * std::tan(0.5 * chi);
  s.c = std::cos(chi);
  return s;
}
}  // namespace

// The first row of lambda = Lbar diag(1 / V_T, 1 / V, 1 / V) C (doc/theory/dynamic-inflow.md, "The steady
// inflow as the trim's inflow").
double steady_pitt_peters_thrust_residual(double mu, double mu_z, double l0, double ct, double cc) {
  const SteadyFlow s = steady_flow(mu, mu_z, l0);
  return l0 - (ct / (2.0 * s.VT) - s.k * cc / s.V);
}

// Rows 2 and 3 with C_T / V_T eliminated by row 1.
Eigen::Vector2d steady_pitt_peters_harmonics(double mu, double mu_z, double l0, double cc, double cs) {
  const SteadyFlow s = steady_flow(mu, mu_z, l0);
  return {2.0 * s.k * (l0 + s.k * cc / s.V) + 4.0 * s.c / (1.0 + s.c) * cc / s.V, 4.0 / (1.0 + s.c) * cs / s.V};
}

// doc/theory/dynamic-inflow.md, "The model as a finite-state inflow": lambda_0 + lambda_1c r cos psi +
// lambda_1s r sin psi with the drives C_T = sum int f dr, C_c = sum int f r cos psi dr, C_s (sin).
FiniteStateInflow pitt_peters_states(const PittPeters& p) {
  FiniteStateInflow m;
  const std::vector<std::string> l = pitt_peters_labels();
  m.states = {{0, false, {1.0}, {1.0}, l[0]}, {1, false, {0.0, 1.0}, {0.0, 1.0}, l[1]},
              {1, true, {0.0, 1.0}, {0.0, 1.0}, l[2]}};
  m.apparent_mass = p.M;
  m.gain_inverse = p.L_inverse;
  m.hub_loads_drive = true;
  return m;
}

std::vector<std::string> pitt_peters_labels() { return {"INFL0", "INFL1C", "INFL1S"}; }

}  // namespace imra::aero
