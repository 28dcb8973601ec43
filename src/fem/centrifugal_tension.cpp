#include "fem/centrifugal_tension.hpp"

#include <algorithm>

namespace imra::fem {

namespace {
// int_{a}^{b} m(s) s ds with m linear from ma (at a) to mb (at b): exact.
double piece(double a, double b, double ma, double mb) {
  // m(s) s is quadratic: Simpson is exact.
  const double c = 0.5 * (a + b), mc = 0.5 * (ma + mb);
  return (b - a) / 6.0 * (ma * a + 4.0 * mc * c + mb * b);
}
}  // namespace

CentrifugalTension::CentrifugalTension(const model::RotorModel& r) : masses_(r.masses) {
  const double a = r.root_offset, b = r.radius;
  xs_.push_back(a);
  for (double x : r.blade.breakpoints(a, b)) xs_.push_back(x);
  xs_.push_back(b);
  for (double x : xs_) ms_.push_back(r.blade.at(x).mass);
  tail_.assign(xs_.size(), 0.0);
  for (int i = static_cast<int>(xs_.size()) - 2; i >= 0; --i)
    tail_[i] = tail_[i + 1] + piece(xs_[i], xs_[i + 1], ms_[i], ms_[i + 1]);
}

double CentrifugalTension::operator()(double x) const {
  double t = 0.0;
  if (x <= xs_.front()) {
    t = tail_.front();
  } else if (x < xs_.back()) {
    auto it = std::upper_bound(xs_.begin(), xs_.end(), x);
    size_t i = static_cast<size_t>(it - xs_.begin());  // xs_[i-1] <= x < xs_[i]
    const double u = (x - xs_[i - 1]) / (xs_[i] - xs_[i - 1]);
    const double mx = ms_[i - 1] + u * (ms_[i] - ms_[i - 1]);
    t = tail_[i] + piece(x, xs_[i], mx, ms_[i]);
  }
  for (const auto& m : masses_)
    if (m.x >= x) t += m.mass * m.x;
  return t;
}

}  // namespace imra::fem
