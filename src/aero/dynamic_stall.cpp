#include "aero/dynamic_stall.hpp"

namespace imra::aero {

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
