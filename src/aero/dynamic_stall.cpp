#include "aero/dynamic_stall.hpp"

#include <stdexcept>

#include <Eigen/Dense>

namespace imra::aero {

DynamicStallParameters fit_centre_of_pressure(DynamicStallParameters p, const StaticNormalForce& cn_static,
                                              const StaticMoment& cm_static, double alpha_min, double alpha_max,
                                              double* residual) {
  constexpr double step = 0.25 * std::numbers::pi / 180.0;
  p.cm0 = cm_static(0.0);
  std::vector<double> rows;  // (1, 1 - f, sin(pi f^m), target) per angle, weighted by c_n
  for (double a = alpha_min; a <= alpha_max + 1e-12; a += step) {
    const double cn = cn_static(a);
    if (std::abs(cn) <= 0.05) continue;
    const double f = static_separation_point(cn_static, p.cn_alpha, a);
    // Fit the moment itself: (c_m - c_m0) = c_n (K0 + K1 (1 - f) + K2 sin(pi f^m)).
    rows.insert(rows.end(), {cn, cn * (1.0 - f), cn * std::sin(std::numbers::pi * std::pow(f, p.m)), cm_static(a) - p.cm0});
  }
  const Eigen::Index n = static_cast<Eigen::Index>(rows.size() / 4);
  if (n < 3) throw std::invalid_argument("fit_centre_of_pressure: fewer than three usable angles");
  Eigen::MatrixXd A(n, 3);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (int j = 0; j < 3; ++j) A(i, j) = rows[static_cast<size_t>(4 * i + j)];
    b[i] = rows[static_cast<size_t>(4 * i + 3)];
  }
  const Eigen::Vector3d K = A.colPivHouseholderQr().solve(b);
  p.K0 = K[0], p.K1 = K[1], p.K2 = K[2];
  if (residual) *residual = (A * K - b).cwiseAbs().maxCoeff();
  return p;
}

PitchingLoop pitching_airfoil(const DynamicStallParameters& p, const StaticNormalForce& cn_static, double mean,
                              double amplitude, double k, int cycles, int steps) {
  const double period = 2.0 * std::numbers::pi / k, ds = period / steps;
  auto alpha = [&](double s) { return mean + amplitude * std::sin(k * s); };
  auto rate = [&](double s) { return amplitude * k * std::cos(k * s); };
  DynamicStallVector x = steady_dynamic_stall_states(p, cn_static, mean);
  auto f = [&](double s, const DynamicStallVector& y) { return dynamic_stall_rates(p, cn_static, alpha(s), rate(s), y); };
  auto axpy = [](const DynamicStallVector& a, double h, const DynamicStallVector& b) {
    DynamicStallVector c;
    for (int i = 0; i < kDynamicStallStates; ++i) c[i] = a[i] + h * b[i];
    return c;
  };
  PitchingLoop out;
  for (int i = 0; i < cycles * steps; ++i) {
    const double s = i * ds;
    const auto k1 = f(s, x), k2 = f(s + ds / 2, axpy(x, ds / 2, k1)), k3 = f(s + ds / 2, axpy(x, ds / 2, k2)),
               k4 = f(s + ds, axpy(x, ds, k3));
    for (int j = 0; j < kDynamicStallStates; ++j) x[j] += ds / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    dynamic_stall_event(p, x);
    if (i >= (cycles - 1) * steps) {
      const double a = alpha(s + ds);
      const DynamicStallLoads L = dynamic_stall_loads(p, a, x);
      out.alpha.push_back(a), out.cn.push_back(L.cn), out.cm.push_back(L.cm), out.cl.push_back(L.cl(a));
    }
  }
  return out;
}

}  // namespace imra::aero
