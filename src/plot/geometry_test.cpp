// Unit tests of the pixel-space geometry helpers.
#include "plot/geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace imra::plot {
namespace {

TEST(Geometry, ClipPolylineSplitsAtTheWindow) {
  const Rect r{0, 0, 10, 10};
  const auto parts = clip_polyline({{-5, 5}, {5, 5}, {5, 20}, {8, 20}, {8, 5}}, r);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_DOUBLE_EQ(parts[0].front().x, 0);
  EXPECT_DOUBLE_EQ(parts[0].back().y, 10);
  EXPECT_DOUBLE_EQ(parts[1].front().y, 10);
  EXPECT_DOUBLE_EQ(parts[1].back().y, 5);
  EXPECT_TRUE(clip_polyline({{20, 20}, {30, 30}}, r).empty());
}

TEST(Geometry, ClipPolygonKeepsTheInside) {
  const auto poly = clip_polygon({{-10, -10}, {20, -10}, {20, 20}, {-10, 20}}, {0, 0, 10, 10});
  ASSERT_EQ(poly.size(), 4u);
  for (const auto& p : poly) {
    EXPECT_TRUE(p.x == 0 || p.x == 10);
    EXPECT_TRUE(p.y == 0 || p.y == 10);
  }
}

TEST(Geometry, DashesFollowThePattern) {
  const auto pieces = apply_dashes({{0, 0}, {100, 0}}, {10, 5});
  ASSERT_EQ(pieces.size(), 7u);  // dashes start at 0, 15, ..., 90
  EXPECT_DOUBLE_EQ(pieces[1].front().x, 15);
  EXPECT_DOUBLE_EQ(pieces[1].back().x, 25);
  EXPECT_DOUBLE_EQ(pieces.back().back().x, 100);
  // Dots: zero-length "on" entries give single-point pieces.
  const auto dots = apply_dashes({{0, 0}, {10, 0}}, {0, 2.5});
  ASSERT_GE(dots.size(), 4u);
  EXPECT_DOUBLE_EQ(dots[1].front().x, 2.5);
}

TEST(Geometry, StrokeCoversTheLineWidth) {
  Triangles t;
  stroke_polyline({{0, 0}, {10, 0}}, 2.0, false, Cap::Butt, t);
  ASSERT_EQ(t.size(), 12u);  // one quad
  for (std::size_t i = 1; i < t.size(); i += 2) EXPECT_FLOAT_EQ(std::abs(t[i]), 1.0f);
  Triangles dot;
  stroke_polyline({{3, 3}}, 2.0, false, Cap::Butt, dot);
  EXPECT_FALSE(dot.empty());  // a single point is drawn as a dot
}

TEST(Geometry, ReduceDenseKeepsColumnExtremes) {
  std::vector<Vec2> line;
  for (int i = 0; i < 1000; ++i) line.push_back({i * 0.01, std::sin(i * 0.7)});  // 10 px wide, 100 points/px
  const auto thin = reduce_dense(line, 1.0);
  EXPECT_LE(thin.size(), 40u);
  EXPECT_DOUBLE_EQ(thin.front().x, line.front().x);
  EXPECT_DOUBLE_EQ(thin.back().x, line.back().x);
  double lo = 1, hi = -1;
  for (const auto& p : thin) {
    lo = std::min(lo, p.y);
    hi = std::max(hi, p.y);
  }
  EXPECT_LT(lo, -0.999);
  EXPECT_GT(hi, 0.999);
  const std::vector<Vec2> sparse = {{0, 0}, {5, 1}, {10, 0}, {15, 1}, {20, 0}, {25, 1}, {30, 0}, {35, 1}};
  EXPECT_EQ(reduce_dense(sparse, 1.0).size(), sparse.size());
}

}  // namespace
}  // namespace imra::plot
