#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/polygon.hpp"

namespace icesim::core {
namespace {

// Tolerances: closed forms evaluated in double precision on O(1)..O(10) m shapes agree to a
// few ulps of the largest term; 1e-12 relative leaves room for the summation order.
constexpr double kRel = 1e-12;

Polygon2 rectangle(double x0, double y0, double w, double h) {
  return {{x0, y0}, {x0 + w, y0}, {x0 + w, y0 + h}, {x0, y0 + h}};
}

Polygon2 regular_hexagon(const Vec2& c, double side, double rotation) {
  Polygon2 p;
  for (int k = 0; k < 6; ++k) {
    const double a = rotation + k * std::numbers::pi / 3.0;
    p.emplace_back(c.x() + side * std::cos(a), c.y() + side * std::sin(a));
  }
  return p;
}

TEST(Polygon, RectangleAreaCentroidMoments) {
  const double w = 4.0, h = 1.5;
  const AreaMoments m = area_moments(rectangle(3.0, -2.0, w, h));
  EXPECT_NEAR(m.area_m2, w * h, kRel * w * h);
  EXPECT_NEAR(m.centroid_m.x(), 5.0, kRel * 5.0);
  EXPECT_NEAR(m.centroid_m.y(), -1.25, kRel * 5.0);
  // I = b h^3 / 12 about the centroidal axis parallel to b (any strength-of-materials text).
  EXPECT_NEAR(m.ixx_m4, w * h * h * h / 12.0, kRel * 10.0);
  EXPECT_NEAR(m.iyy_m4, h * w * w * w / 12.0, kRel * 10.0);
  EXPECT_NEAR(m.ixy_m4, 0.0, kRel * 10.0);
}

TEST(Polygon, RightTriangleAreaCentroidMoments) {
  const double b = 3.0, h = 2.0;
  const Polygon2 t{{1.0, 1.0}, {1.0 + b, 1.0}, {1.0, 1.0 + h}};
  const AreaMoments m = area_moments(t);
  EXPECT_NEAR(m.area_m2, 0.5 * b * h, kRel);
  EXPECT_NEAR(m.centroid_m.x(), 1.0 + b / 3.0, kRel);
  EXPECT_NEAR(m.centroid_m.y(), 1.0 + h / 3.0, kRel);
  // Centroidal moments of a right triangle with legs on +x and +y: b h^3/36, h b^3/36 and the
  // product of area -b^2 h^2 / 72 (e.g. Gere & Goodno, Mechanics of Materials, appendix E).
  EXPECT_NEAR(m.ixx_m4, b * h * h * h / 36.0, kRel);
  EXPECT_NEAR(m.iyy_m4, h * b * b * b / 36.0, kRel);
  EXPECT_NEAR(m.ixy_m4, -b * b * h * h / 72.0, kRel);
}

TEST(Polygon, RegularHexagonAnyRotation) {
  const double a = 2.5;
  for (double rot : {0.0, 0.3, 1.1}) {
    const AreaMoments m = area_moments(regular_hexagon({-7.0, 12.0}, a, rot));
    // Area 3 sqrt(3)/2 a^2; centroidal I = 5 sqrt(3)/16 a^4 about every axis, I_xy = 0.
    const double i = 5.0 * std::sqrt(3.0) / 16.0 * std::pow(a, 4);
    EXPECT_NEAR(m.area_m2, 1.5 * std::sqrt(3.0) * a * a, kRel * 20.0);
    EXPECT_NEAR(m.centroid_m.x(), -7.0, kRel * 20.0);
    EXPECT_NEAR(m.centroid_m.y(), 12.0, kRel * 20.0);
    EXPECT_NEAR(m.ixx_m4, i, kRel * 100.0);
    EXPECT_NEAR(m.iyy_m4, i, kRel * 100.0);
    EXPECT_NEAR(m.ixy_m4, 0.0, kRel * 100.0);
  }
}

TEST(Polygon, OrientationAndReversal) {
  Polygon2 p = rectangle(0, 0, 2, 1);
  EXPECT_TRUE(is_counter_clockwise(p));
  std::reverse(p.begin(), p.end());
  EXPECT_FALSE(is_counter_clockwise(p));
  EXPECT_DOUBLE_EQ(signed_area(p), -2.0);
  make_counter_clockwise(p);
  EXPECT_DOUBLE_EQ(signed_area(p), 2.0);
}

TEST(Polygon, Convexity) {
  EXPECT_TRUE(is_convex(rectangle(0, 0, 1, 1)));
  const Polygon2 l_shape{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  EXPECT_FALSE(is_convex(l_shape));
  // A pentagram turns left at every vertex but winds twice.
  Polygon2 star;
  for (int k = 0; k < 5; ++k) {
    const double a = k * 4.0 * std::numbers::pi / 5.0;
    star.emplace_back(std::cos(a), std::sin(a));
  }
  EXPECT_FALSE(is_convex(star));
  const Polygon2 with_collinear{{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_TRUE(is_convex(with_collinear));
  Polygon2 cw = rectangle(0, 0, 1, 1);
  std::reverse(cw.begin(), cw.end());
  EXPECT_TRUE(is_convex(cw));  // convexity does not depend on orientation
  EXPECT_FALSE(is_convex(Polygon2{{0, 0}, {1, 0}}));
}

TEST(Polygon, ConvexHullMonotoneChain) {
  std::mt19937_64 rng(5);
  std::vector<Vec2> pts{{0, 0}, {4, 0}, {4, 3}, {0, 3}, {2, 0}, {4, 1.5}};  // corners + collinear
  for (int k = 0; k < 200; ++k) {
    const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
    const double v = static_cast<double>(rng() >> 11) * 0x1.0p-53;
    pts.emplace_back(0.01 + 3.98 * u, 0.01 + 2.98 * v);
  }
  const Polygon2 hull = convex_hull(pts);
  ASSERT_EQ(hull.size(), 4u);
  EXPECT_TRUE(is_counter_clockwise(hull));
  EXPECT_DOUBLE_EQ(signed_area(hull), 12.0);
  EXPECT_EQ(hull[0], Vec2(0, 0));
  for (std::size_t k = 6; k < pts.size(); ++k) EXPECT_TRUE(contains(hull, pts[k]));
  EXPECT_EQ(convex_hull({{1, 1}, {1, 1}}).size(), 1u);
}

TEST(Polygon, PointInPolygon) {
  const Polygon2 l_shape{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  EXPECT_TRUE(contains(l_shape, {0.5, 0.5}));
  EXPECT_TRUE(contains(l_shape, {0.5, 1.5}));
  EXPECT_FALSE(contains(l_shape, {1.5, 1.5}));  // the notch
  EXPECT_FALSE(contains(l_shape, {-0.1, 0.5}));
  EXPECT_FALSE(contains(l_shape, {2.5, 0.5}));
}

TEST(Polygon, HalfPlaneClip) {
  const Polygon2 sq = rectangle(0, 0, 2, 2);
  Polygon2 out;
  clip_half_plane(sq, {1, 0}, 0.5, out);  // keep x <= 0.5
  EXPECT_NEAR(signed_area(out), 1.0, kRel);
  EXPECT_TRUE(is_counter_clockwise(out));
  clip_half_plane(sq, Vec2(1, 1).normalized(), std::sqrt(0.5), out);  // keep x + y <= 1
  EXPECT_NEAR(signed_area(out), 0.5, kRel);
  EXPECT_EQ(out.size(), 3u);
  clip_half_plane(sq, {0, 1}, 5.0, out);
  EXPECT_EQ(out.size(), 4u);
  EXPECT_NEAR(signed_area(out), 4.0, kRel);
  clip_half_plane(sq, {0, 1}, -1.0, out);
  EXPECT_TRUE(out.empty());
}

TEST(Polygon, ShrinkAndInset) {
  const Polygon2 hex = regular_hexagon({3, 4}, 2.0, 0.2);
  const Polygon2 s = scaled_about_centroid(hex, 0.6);
  EXPECT_NEAR(signed_area(s), 0.36 * signed_area(hex), kRel * 20.0);
  EXPECT_NEAR((centroid(s) - centroid(hex)).norm(), 0.0, kRel * 10.0);
  for (const Vec2& v : s) EXPECT_TRUE(contains(hex, v));

  const Polygon2 in = inset(rectangle(0, 0, 2, 4), 0.25);
  EXPECT_NEAR(signed_area(in), 1.5 * 3.5, kRel * 10.0);
  // A triangle eroded by d is similar about the incentre with ratio (r - d)/r (r the inradius):
  // right triangle 3-4-5 has r = (3 + 4 - 5)/2 = 1.
  const Polygon2 tri{{0, 0}, {4, 0}, {0, 3}};
  EXPECT_NEAR(signed_area(inset(tri, 0.5)), 6.0 * 0.25, kRel * 10.0);
  EXPECT_TRUE(inset(tri, 1.2).empty());
}

TEST(Polygon, RemoveDegenerateVertices) {
  Polygon2 p{{0, 0}, {1, 0}, {1, 1e-15}, {2, 0}, {2, 2}, {2, 2 + 1e-13}, {0, 2}};
  remove_degenerate_vertices(p, 1e-9);
  EXPECT_EQ(p.size(), 4u);
  EXPECT_NEAR(signed_area(p), 4.0, 1e-12);
}

}  // namespace
}  // namespace icesim::core
