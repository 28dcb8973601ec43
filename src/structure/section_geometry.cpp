#include "structure/section_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace imra::structure {

namespace {

double signed_area(const std::vector<Point2>& v) {
  double a = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Point2& p = v[i];
    const Point2& q = v[(i + 1) % v.size()];
    a += p.y * q.z - q.y * p.z;
  }
  return 0.5 * a;
}

}  // namespace

void CrossSection::add_rectangle(const RectanglePatch& r, int material, std::string name) {
  if (!(r.y_min < r.y_max) || !(r.z_min < r.z_max)) {
    throw std::invalid_argument("CrossSection::add_rectangle: empty or inverted rectangle '" + name + "'");
  }
  patches_.push_back(SectionPatch{r, material, std::move(name)});
}

void CrossSection::add_polygon(PolygonPatch p, int material, std::string name) {
  if (p.vertices.size() < 3 || signed_area(p.vertices) == 0.0) {
    throw std::invalid_argument("CrossSection::add_polygon: degenerate polygon '" + name + "'");
  }
  patches_.push_back(SectionPatch{std::move(p), material, std::move(name)});
}

void CrossSection::append(const CrossSection& other) {
  patches_.insert(patches_.end(), other.patches_.begin(), other.patches_.end());
}

std::vector<int> CrossSection::materials() const {
  std::vector<int> m;
  for (const auto& p : patches_) m.push_back(p.material);
  std::sort(m.begin(), m.end());
  m.erase(std::unique(m.begin(), m.end()), m.end());
  return m;
}

CrossSection solid_rectangle(double c, double h, int material, Point2 centre) {
  if (!(c > 0.0) || !(h > 0.0)) throw std::invalid_argument("solid_rectangle: c and h must be > 0");
  CrossSection s;
  s.add_rectangle({centre.y - 0.5 * c, centre.y + 0.5 * c, centre.z - 0.5 * h, centre.z + 0.5 * h}, material,
                  "solid rectangle");
  return s;
}

CrossSection thin_walled_box(const BoxDimensions& b, const BoxMaterials& m, Point2 centre) {
  if (!(b.c > 0.0) || !(b.h > 0.0) || !(b.t1 > 0.0) || !(b.t2 > 0.0) || !(2.0 * b.t1 < b.h) ||
      !(2.0 * b.t2 < b.c)) {
    throw std::invalid_argument("thin_walled_box: need c, h, t1, t2 > 0, 2 t1 < h, 2 t2 < c");
  }
  const double y0 = centre.y, z0 = centre.z;
  const double yo = 0.5 * b.c;          // outer face of the vertical walls
  const double ym = yo - 0.5 * b.t2;    // mid-thickness of the vertical walls
  const double yi = yo - b.t2;          // inner face of the vertical walls
  const double zo = 0.5 * b.h;          // outer face of the horizontal walls
  const double zi = zo - b.t1;          // inner face of the horizontal walls
  CrossSection s;
  s.add_rectangle({y0 - yo, y0 + yo, z0 + zi, z0 + zo}, m.top, "top flange");
  s.add_rectangle({y0 - yo, y0 + yo, z0 - zo, z0 - zi}, m.bottom, "bottom flange");
  s.add_rectangle({y0 + ym, y0 + yo, z0 - zi, z0 + zi}, m.le_outer, "LE wall outer half");
  s.add_rectangle({y0 + yi, y0 + ym, z0 - zi, z0 + zi}, m.le_inner, "LE wall inner half");
  s.add_rectangle({y0 - yo, y0 - ym, z0 - zi, z0 + zi}, m.te_outer, "TE wall outer half");
  s.add_rectangle({y0 - ym, y0 - yi, z0 - zi, z0 + zi}, m.te_inner, "TE wall inner half");
  return s;
}

CrossSection ellipse(double a, double b, int n, int material, Point2 centre) {
  if (!(a > 0.0) || !(b > 0.0) || n < 3) throw std::invalid_argument("ellipse: need a, b > 0 and n >= 3");
  PolygonPatch p;
  p.vertices.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * std::numbers::pi * i / n;
    p.vertices.push_back({centre.y + a * std::cos(t), centre.z + b * std::sin(t)});
  }
  CrossSection s;
  s.add_polygon(std::move(p), material, "ellipse");
  return s;
}

CrossSection naca_00xx(double chord, double t, double x_ea, int n, int material, bool closed_te) {
  if (!(chord > 0.0) || !(t > 0.0) || n < 3) throw std::invalid_argument("naca_00xx: bad arguments");
  const double a4 = closed_te ? 0.1036 : 0.1015;
  auto half_thickness = [&](double s) {
    return 5.0 * t * chord *
           (0.2969 * std::sqrt(s) - 0.1260 * s - 0.3516 * s * s + 0.2843 * s * s * s - a4 * s * s * s * s);
  };
  auto y_of = [&](double s) { return (x_ea - s) * chord; };
  PolygonPatch p;
  // Upper surface from the trailing edge (s = 1) to the leading edge (s = 0),
  // then the lower surface back toward the trailing edge: clockwise in (y0, z0)
  // (the moment formulas accept either orientation).
  for (int i = n - 1; i >= 0; --i) {
    const double s = 0.5 * (1.0 - std::cos(std::numbers::pi * i / (n - 1)));
    p.vertices.push_back({y_of(s), half_thickness(s)});
  }
  for (int i = 1; i < n - 1; ++i) {
    const double s = 0.5 * (1.0 - std::cos(std::numbers::pi * i / (n - 1)));
    p.vertices.push_back({y_of(s), -half_thickness(s)});
  }
  if (!closed_te) p.vertices.push_back({y_of(1.0), -half_thickness(1.0)});
  // For the closed trailing edge the s = 1 upper vertex has z = 0 (to within
  // the 4-digit coefficients) and closes the polygon.
  CrossSection s;
  s.add_polygon(std::move(p), material, "NACA 00xx");
  return s;
}

}  // namespace imra::structure
