#include "structure/section_integrals.hpp"

#include <stdexcept>

namespace imra::structure {

namespace {

void check_exponents(int p, int q) {
  if (p < 0 || q < 0) throw std::invalid_argument("moment: exponents must be >= 0");
}

}  // namespace

double moment(const RectanglePatch& r, int p, int q) {
  check_exponents(p, q);
  return rectangle_moment(r.y_min, r.y_max, r.z_min, r.z_max, p, q);
}

double moment(const PolygonPatch& g, int p, int q) {
  check_exponents(p, q);
  std::vector<double> y, z;
  y.reserve(g.vertices.size());
  z.reserve(g.vertices.size());
  for (const Point2& v : g.vertices) {
    y.push_back(v.y);
    z.push_back(v.z);
  }
  return polygon_moment(y, z, p, q);
}

double moment(const SectionPatch& s, int p, int q) {
  return std::visit([&](const auto& shape) { return moment(shape, p, q); }, s.shape);
}

double moment(const CrossSection& s, int p, int q) {
  double m = 0.0;
  for (const SectionPatch& patch : s.patches()) m += moment(patch, p, q);
  return m;
}

double moment(const CrossSection& s, int material, int p, int q) {
  double m = 0.0;
  for (const SectionPatch& patch : s.patches()) {
    if (patch.material == material) m += moment(patch, p, q);
  }
  return m;
}

double SectionIntegrals::I(int i) const {
  if (i < 1 || i > 10) throw std::out_of_range("SectionIntegrals::I: index must be 1..10");
  return values[static_cast<std::size_t>(i - 1)];
}

SectionIntegrals& SectionIntegrals::operator+=(const SectionIntegrals& o) {
  for (std::size_t i = 0; i < values.size(); ++i) values[i] += o.values[i];
  return *this;
}

SectionIntegrals section_integrals(const SectionPatch& s) {
  SectionIntegrals r;
  for (std::size_t i = 0; i < r.values.size(); ++i) {
    r.values[i] = moment(s, SectionIntegrals::exponents[i].first, SectionIntegrals::exponents[i].second);
  }
  return r;
}

SectionIntegrals section_integrals(const CrossSection& s) {
  SectionIntegrals r;
  for (const SectionPatch& patch : s.patches()) r += section_integrals(patch);
  return r;
}

std::map<int, SectionIntegrals> section_integrals_by_material(const CrossSection& s) {
  std::map<int, SectionIntegrals> r;
  for (const SectionPatch& patch : s.patches()) r[patch.material] += section_integrals(patch);
  return r;
}

}  // namespace imra::structure
