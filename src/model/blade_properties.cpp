#include "model/blade_properties.hpp"

#include <algorithm>
#include <stdexcept>

namespace imra::model {

BladeProperties::BladeProperties(std::vector<Station> stations) : stations_(std::move(stations)) {
  if (stations_.empty()) throw std::invalid_argument("BladeProperties: no stations");
  for (size_t i = 1; i < stations_.size(); ++i)
    if (!(stations_[i].x > stations_[i - 1].x))
      throw std::invalid_argument("BladeProperties: stations must increase strictly");
}

SectionProperties BladeProperties::at(double x) const {
  if (x <= stations_.front().x) return stations_.front().p;
  if (x >= stations_.back().x) return stations_.back().p;
  auto hi = std::upper_bound(stations_.begin(), stations_.end(), x,
                             [](double v, const Station& s) { return v < s.x; });
  auto lo = hi - 1;
  const double t = (x - lo->x) / (hi->x - lo->x);
  auto lerp = [t](double a, double b) { return a + t * (b - a); };
  const SectionProperties &a = lo->p, &b = hi->p;
  SectionProperties r;
  r.mass = lerp(a.mass, b.mass);
  r.ei_flap = lerp(a.ei_flap, b.ei_flap);
  r.ei_lag = lerp(a.ei_lag, b.ei_lag);
  r.gj = lerp(a.gj, b.gj);
  r.ea = lerp(a.ea, b.ea);
  r.km1 = lerp(a.km1, b.km1);
  r.km2 = lerp(a.km2, b.km2);
  r.eg = lerp(a.eg, b.eg);
  r.xa = lerp(a.xa, b.xa);
  r.chord = lerp(a.chord, b.chord);
  r.twist = lerp(a.twist, b.twist);
  return r;
}

std::vector<double> BladeProperties::breakpoints(double a, double b) const {
  std::vector<double> out;
  for (const auto& s : stations_)
    if (s.x > a && s.x < b) out.push_back(s.x);
  return out;
}

void BladeProperties::scale_ei_flap(double f) {
  for (auto& s : stations_) s.p.ei_flap *= f;
}
void BladeProperties::scale_ei_lag(double f) {
  for (auto& s : stations_) s.p.ei_lag *= f;
}
void BladeProperties::scale_gj(double f) {
  for (auto& s : stations_) s.p.gj *= f;
}

}  // namespace imra::model
