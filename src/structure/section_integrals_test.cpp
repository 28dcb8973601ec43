// Tests of structure/section_geometry.hpp and structure/section_integrals.hpp.
#include "structure/section_integrals.hpp"

#include "fem/gauss_quadrature.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace imra::structure {
namespace {

double triangle_quadrature(Point2 a, Point2 b, Point2 c, int p, int q) {
  // the one Gauss-Legendre rule (fem/gauss_quadrature.hpp, tested against closed forms there)
  const std::vector<double>& x = fem::gauss_legendre(10).points;
  const std::vector<double>& w = fem::gauss_legendre(10).weights;
  const double det = std::abs((b.y - a.y) * (c.z - b.z) - (b.z - a.z) * (c.y - b.y));
  double sum = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (std::size_t j = 0; j < x.size(); ++j) {
      const double u = x[i], v = x[j];
      const double y = a.y + u * (b.y - a.y) + u * v * (c.y - b.y);
      const double z = a.z + u * (b.z - a.z) + u * v * (c.z - b.z);
      sum += w[i] * w[j] * u * det * std::pow(y, p) * std::pow(z, q);
    }
  }
  return sum;
}

PolygonPatch rectangle_polygon(const RectanglePatch& r, bool clockwise) {
  PolygonPatch g{{{r.y_min, r.z_min}, {r.y_max, r.z_min}, {r.y_max, r.z_max}, {r.y_min, r.z_max}}};
  if (clockwise) std::reverse(g.vertices.begin(), g.vertices.end());
  return g;
}

TEST(SectionIntegrals, CentredRectangleClosedForms) {
  const double c = 0.3, h = 0.05;
  const SectionIntegrals I = section_integrals(solid_rectangle(c, h, 0));
  EXPECT_NEAR(I.I(1), c * h, 1e-17);
  EXPECT_NEAR(I.I(2), 0.0, 1e-18);
  EXPECT_NEAR(I.I(3), 0.0, 1e-18);
  EXPECT_NEAR(I.I(4), h * c * c * c / 12.0, 1e-18);  // lag second moment
  EXPECT_NEAR(I.I(5), 0.0, 1e-18);
  EXPECT_NEAR(I.I(6), c * h * h * h / 12.0, 1e-18);  // flap second moment
  for (int i = 7; i <= 10; ++i) EXPECT_NEAR(I.I(i), 0.0, 1e-18);
  EXPECT_NEAR(moment(solid_rectangle(c, h, 0), 4, 0), h * std::pow(c, 5) / 80.0, 1e-18);
  EXPECT_NEAR(moment(solid_rectangle(c, h, 0), 2, 2), c * c * c * h * h * h / 144.0, 1e-18);
  EXPECT_THROW(static_cast<void>(I.I(0)), std::out_of_range);
  EXPECT_THROW(static_cast<void>(I.I(11)), std::out_of_range);
}

TEST(SectionIntegrals, OffsetRectangleParallelAxisAndHandValues) {
  // [1, 3] x [2, 5]: area 6, centroid (2, 3.5).
  const CrossSection s = solid_rectangle(2.0, 3.0, 0, {2.0, 3.5});
  const SectionIntegrals I = section_integrals(s);
  EXPECT_DOUBLE_EQ(I.I(1), 6.0);
  EXPECT_DOUBLE_EQ(I.I(2), 12.0);
  EXPECT_DOUBLE_EQ(I.I(3), 21.0);
  EXPECT_NEAR(I.I(4), 3.0 * 8.0 / 12.0 + 6.0 * 4.0, 1e-13);     // 26
  EXPECT_NEAR(I.I(5), 6.0 * 2.0 * 3.5, 1e-13);                  // 42
  EXPECT_NEAR(I.I(6), 2.0 * 27.0 / 12.0 + 6.0 * 12.25, 1e-13);  // 78
  EXPECT_NEAR(I.I(7), (81.0 - 1.0) / 4.0 * 3.0, 1e-12);         // 60
  EXPECT_NEAR(I.I(8), 26.0 / 3.0 * 21.0 / 2.0, 1e-12);          // 91
  EXPECT_NEAR(I.I(9), 8.0 / 2.0 * 117.0 / 3.0, 1e-12);          // 156
  EXPECT_NEAR(I.I(10), 2.0 * (625.0 - 16.0) / 4.0, 1e-12);      // 304.5
}

TEST(SectionIntegrals, PolygonByGreenEqualsRectangleEitherOrientation) {
  const RectanglePatch r{-0.7, 1.9, -0.4, 0.35};
  for (bool cw : {false, true}) {
    const PolygonPatch g = rectangle_polygon(r, cw);
    for (int p = 0; p <= 6; ++p) {
      for (int q = 0; p + q <= 6; ++q) {
        const double ref = moment(r, p, q);
        EXPECT_NEAR(moment(g, p, q), ref, 1e-13 * std::max(1.0, std::abs(ref))) << p << "," << q;
      }
    }
  }
}

TEST(SectionIntegrals, TriangleMomentsAgainstHandValues) {
  // (0,0), (2,0), (0,3): integral of y^2 z = 36 B(3,3) = 36 * 2!2!/5! = 1.2.
  const PolygonPatch t{{{0, 0}, {2, 0}, {0, 3}}};
  EXPECT_NEAR(moment(t, 0, 0), 3.0, 1e-15);
  EXPECT_NEAR(moment(t, 2, 1), 1.2, 1e-14);
  // (1,1), (4,2), (2,5): area 11/2, centroid y = 7/3; integral of y^2 =
  // A/6 (y1^2 + y2^2 + y3^2 + y1 y2 + y2 y3 + y3 y1) = 5.5/6 * 35.
  const PolygonPatch u{{{1, 1}, {4, 2}, {2, 5}}};
  EXPECT_NEAR(moment(u, 0, 0), 5.5, 1e-14);
  EXPECT_NEAR(moment(u, 1, 0), 5.5 * 7.0 / 3.0, 1e-13);
  EXPECT_NEAR(moment(u, 2, 0), 5.5 / 6.0 * 35.0, 1e-13);
  EXPECT_NEAR(moment(u, 0, 1), 5.5 * 8.0 / 3.0, 1e-13);
}

TEST(SectionIntegrals, PolygonMomentsAgainstIndependentQuadratureUpToDegreeEight) {
  const Point2 a{0.3, -0.2}, b{1.4, 0.5}, c{-0.6, 1.1}, d{-0.9, -0.7};
  const PolygonPatch quad{{a, b, c, d}};  // convex, split into (a,b,c) + (a,c,d)
  for (int p = 0; p <= 8; ++p) {
    for (int q = 0; p + q <= 8; ++q) {
      const double ref = triangle_quadrature(a, b, c, p, q) + triangle_quadrature(a, c, d, p, q);
      EXPECT_NEAR(moment(quad, p, q), ref, 1e-13 * std::max(1.0, std::abs(ref))) << p << "," << q;
    }
  }
}

TEST(SectionIntegrals, BoxOfPatchesEqualsDifferenceOfTwoRectangles) {
  const BoxDimensions box{0.12, 0.03, 0.002, 0.003};
  const Point2 centre{0.01, -0.004};
  const CrossSection s = thin_walled_box(box, BoxMaterials::uniform(0), centre);
  ASSERT_EQ(s.patches().size(), 6u);
  const CrossSection outer = solid_rectangle(box.c, box.h, 0, centre);
  const CrossSection inner = solid_rectangle(box.c - 2 * box.t2, box.h - 2 * box.t1, 0, centre);
  for (int p = 0; p <= 4; ++p) {
    for (int q = 0; p + q <= 4; ++q) {
      const double ref = moment(outer, p, q) - moment(inner, p, q);
      EXPECT_NEAR(moment(s, p, q), ref, 1e-12 * std::abs(moment(outer, p, q)) + 1e-22) << p << "," << q;
    }
  }
}

TEST(SectionIntegrals, MaterialBookkeepingSumsToTheWholeSection) {
  const BoxDimensions box{0.2, 0.05, 0.004, 0.006};
  const CrossSection s = thin_walled_box(box, BoxMaterials::flanges_and_inner_sides(3, 7));
  EXPECT_EQ(s.materials(), (std::vector<int>{3, 7}));
  const auto by = section_integrals_by_material(s);
  ASSERT_EQ(by.size(), 2u);
  const SectionIntegrals total = section_integrals(s);
  for (int i = 1; i <= 10; ++i) {
    EXPECT_NEAR(by.at(3).I(i) + by.at(7).I(i), total.I(i), 1e-15 * std::max(1.0, std::abs(total.I(i))));
  }
  // Material 7: the two inner half walls, y in +-[c/2 - t2, c/2 - t2/2], |z| < h/2 - t1.
  const double yi = 0.5 * box.c - box.t2, ym = 0.5 * box.c - 0.5 * box.t2, zi = 0.5 * box.h - box.t1;
  EXPECT_NEAR(by.at(7).I(1), 2.0 * (ym - yi) * 2.0 * zi, 1e-17);
  EXPECT_NEAR(by.at(7).I(4), 2.0 * (ym * ym * ym - yi * yi * yi) / 3.0 * 2.0 * zi, 1e-18);
  EXPECT_NEAR(by.at(7).I(2), 0.0, 1e-18);  // symmetric pair
  EXPECT_NEAR(moment(s, 7, 2, 0), by.at(7).I(4), 1e-20);
  // A section appended to another sums.
  CrossSection twice = s;
  twice.append(s);
  EXPECT_NEAR(section_integrals(twice).I(6), 2.0 * total.I(6), 1e-18);
}

TEST(SectionIntegrals, EllipsePolygonConvergesToClosedForm) {
  const double a = 0.25, b = 0.04;
  const CrossSection s = ellipse(a, b, 4000, 0);
  const double pi = std::numbers::pi;
  EXPECT_NEAR(moment(s, 0, 0) / (pi * a * b), 1.0, 1e-6);
  EXPECT_NEAR(moment(s, 2, 0) / (pi * a * a * a * b / 4.0), 1.0, 1e-6);
  EXPECT_NEAR(moment(s, 0, 2) / (pi * a * b * b * b / 4.0), 1.0, 1e-6);
  EXPECT_NEAR(moment(s, 2, 2) / (pi * a * a * a * b * b * b / 24.0), 1.0, 3e-6);  // O(n^-2)
  EXPECT_NEAR(moment(s, 1, 1), 0.0, 1e-18);
}

TEST(SectionIntegrals, Naca0012AreaAndSymmetry) {
  const double chord = 1.0, t = 0.12;
  const CrossSection s = naca_00xx(chord, t, 0.25, 400, 0);
  // Area = 2 * 5 t c^2 (0.2969 * 2/3 - 0.1260/2 - 0.3516/3 + 0.2843/4 - 0.1036/5).
  const double area = 10.0 * t * (0.2969 * 2.0 / 3.0 - 0.0630 - 0.3516 / 3.0 + 0.2843 / 4.0 - 0.1036 / 5.0);
  EXPECT_NEAR(moment(s, 0, 0) / area, 1.0, 1e-4);
  for (auto [p, q] : {std::pair{0, 1}, {1, 1}, {2, 1}, {0, 3}}) EXPECT_NEAR(moment(s, p, q), 0.0, 1e-14);
  // The leading edge is at +0.25 chord: the centroid is aft of it, near 0.42 c from the LE.
  const double yc = moment(s, 1, 0) / moment(s, 0, 0);
  EXPECT_NEAR(0.25 - yc, 0.42, 0.01);
}

TEST(SectionGeometry, RejectsBadInput) {
  CrossSection s;
  EXPECT_THROW(s.add_rectangle({1.0, 0.0, 0.0, 1.0}, 0), std::invalid_argument);
  EXPECT_THROW(s.add_polygon(PolygonPatch{{{0, 0}, {1, 1}}}, 0), std::invalid_argument);
  EXPECT_THROW(s.add_polygon(PolygonPatch{{{0, 0}, {1, 1}, {2, 2}}}, 0), std::invalid_argument);
  EXPECT_THROW(thin_walled_box({0.1, 0.02, 0.011, 0.001}, BoxMaterials::uniform(0)), std::invalid_argument);
  EXPECT_THROW(solid_rectangle(0.0, 1.0, 0), std::invalid_argument);
  EXPECT_THROW(static_cast<void>(moment(solid_rectangle(1.0, 1.0, 0), -1, 0)), std::invalid_argument);
}

}  // namespace
}  // namespace imra::structure
