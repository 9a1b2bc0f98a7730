#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/polygon.hpp"
#include "ice/floe_field_generator.hpp"
#include "ice/floe_shape.hpp"

namespace icesim::ice {
namespace {

using core::Polygon2;
using core::Vec2;

double equivalent_diameter(const Polygon2& p) {
  return std::sqrt(4.0 * core::signed_area(p) / std::numbers::pi);
}

std::vector<Polygon2> outlines(const FloeField& f) {
  std::vector<Polygon2> out(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) out[i] = f.outline(i);
  return out;
}

// Number of overlapping pairs by bounding boxes, then the separating-axis test.
std::size_t count_overlaps(const std::vector<Polygon2>& polys) {
  struct Box {
    double x0, x1, y0, y1;
    std::size_t i;
  };
  std::vector<Box> boxes;
  for (std::size_t i = 0; i < polys.size(); ++i) {
    Box b{INFINITY, -INFINITY, INFINITY, -INFINITY, i};
    for (const Vec2& v : polys[i]) {
      b.x0 = std::min(b.x0, v.x());
      b.x1 = std::max(b.x1, v.x());
      b.y0 = std::min(b.y0, v.y());
      b.y1 = std::max(b.y1, v.y());
    }
    boxes.push_back(b);
  }
  std::sort(boxes.begin(), boxes.end(), [](const Box& a, const Box& b) { return a.x0 < b.x0; });
  std::size_t overlaps = 0;
  for (std::size_t a = 0; a < boxes.size(); ++a) {
    for (std::size_t b = a + 1; b < boxes.size() && boxes[b].x0 <= boxes[a].x1; ++b) {
      if (boxes[b].y0 > boxes[a].y1 || boxes[b].y1 < boxes[a].y0) continue;
      if (core::convex_polygons_overlap(polys[boxes[a].i], polys[boxes[b].i])) ++overlaps;
    }
  }
  return overlaps;
}

TEST(SeparatingAxis, DetectsOverlapAndSeparation) {
  // The checker the generator tests rely on must be able to fail.
  const Polygon2 a{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  const Polygon2 b{{1.5, 1.5}, {3, 1.5}, {3, 3}};
  const Polygon2 c{{2.1, 0}, {4, 0}, {4, 1}};
  const Polygon2 d{{1.0, 2.5}, {3.0, 0.5}, {3.0, 2.5}};  // separated only along a diagonal axis
  const Polygon2 e{{0, 0}, {1, 0}, {0, 1}};
  const Polygon2 f{{0.6, 0.6}, {2, 0.6}, {0.6, 2}};
  EXPECT_TRUE(core::convex_polygons_overlap(a, b));
  EXPECT_FALSE(core::convex_polygons_overlap(a, c));
  EXPECT_TRUE(core::convex_polygons_overlap(a, d));
  EXPECT_FALSE(core::convex_polygons_overlap(e, f));
  EXPECT_EQ(count_overlaps({a, b, c}), 1u);
}

class Concentration : public ::testing::TestWithParam<double> {};

TEST_P(Concentration, ReachedWithoutOverlapAndSizesWithinSpread) {
  FloeFieldParams p;
  p.width_m = 250.0;
  p.length_m = 200.0;
  p.concentration = GetParam();
  p.floe_size_m = 10.0;
  p.size_spread = 0.2;
  p.thickness_m = 0.5;
  p.thickness_spread = 0.2;
  p.seed = 42;
  const GeneratedFloeField g = generate_floe_field(p);
  const std::vector<Polygon2> polys = outlines(g.field);
  ASSERT_EQ(polys.size(), g.stats.floe_count);
  ASSERT_GT(polys.size(), 40u);

  // Target within 1 % absolute (the requirement); the method reaches it to rounding unless a
  // floe had to be left undersized, which it reports.
  const double achieved = g.field.total_area_m2() / (p.width_m * p.length_m);
  EXPECT_NEAR(achieved, p.concentration, 0.01);
  EXPECT_NEAR(g.stats.achieved_concentration, achieved, 1e-12);
  EXPECT_EQ(g.stats.undersized_count, 0u);
  EXPECT_LT(g.stats.max_relative_cell_area_error, 1e-3);

  EXPECT_EQ(count_overlaps(polys), 0u);
  for (std::size_t i = 0; i < polys.size(); ++i) {
    const Polygon2& q = polys[i];
    ASSERT_TRUE(core::is_counter_clockwise(q)) << "floe " << i;
    ASSERT_TRUE(core::is_convex(q)) << "floe " << i;
    for (const Vec2& v : q) {
      ASSERT_TRUE(v.x() > 0.0 && v.x() < p.width_m && v.y() > 0.0 && v.y() < p.length_m);
    }
    // Sizes uniform in 10 m +/- 20 %; 1e-9 relative allows for the rounding of the area.
    const double d = equivalent_diameter(q);
    EXPECT_GE(d, 8.0 * (1.0 - 1e-9)) << "floe " << i;
    EXPECT_LE(d, 12.0 * (1.0 + 1e-9)) << "floe " << i;
    // Every generated floe must be accepted as a rigid body by the ice-field block.
    EXPECT_NO_THROW(FloeShape(q, g.field.thickness_m(i), 900.0)) << "floe " << i;
    EXPECT_GE(g.field.thickness_m(i), 0.4);
    EXPECT_LE(g.field.thickness_m(i), 0.6);
  }
  // Mean of U(8, 12) is 10 m with standard error 1.15 / sqrt(n) (< 0.18 m for n > 40); 5 sigma.
  EXPECT_NEAR(g.stats.mean_size_m, 10.0,
              5.0 * 1.155 / std::sqrt(static_cast<double>(polys.size())));
  EXPECT_NEAR(g.stats.mean_thickness_m, 0.5,
              5.0 * 0.0577 / std::sqrt(static_cast<double>(polys.size())));
}

INSTANTIATE_TEST_SUITE_P(Targets, Concentration, ::testing::Values(0.1, 0.3, 0.5, 0.7, 0.9));

TEST(FloeFieldGenerator, NarrowChannelField) {
  // A channel one to two floes wide (brash-ice channel style): the grid degenerates to a row.
  FloeFieldParams p;
  p.width_m = 400.0;
  p.length_m = 14.0;
  p.concentration = 0.85;
  p.floe_size_m = 10.0;
  p.size_spread = 0.2;
  p.seed = 5;
  const GeneratedFloeField g = generate_floe_field(p);
  EXPECT_NEAR(g.stats.achieved_concentration, 0.85, 0.01);
  EXPECT_EQ(g.stats.undersized_count, 0u);
  EXPECT_EQ(count_overlaps(outlines(g.field)), 0u);
  EXPECT_GE(g.stats.min_size_m, 8.0 * (1.0 - 1e-9));
  EXPECT_LE(g.stats.max_size_m, 12.0 * (1.0 + 1e-9));
}

TEST(FloeFieldGenerator, SameSeedSameFieldDifferentSeedDifferentField) {
  FloeFieldParams p;
  p.width_m = 120.0;
  p.length_m = 100.0;
  p.concentration = 0.6;
  p.seed = 7;
  const FloeField a = generate_floe_field(p).field;
  const FloeField b = generate_floe_field(p).field;
  EXPECT_TRUE(a == b);  // bit for bit: every coordinate and thickness compared exactly
  p.seed = 8;
  const FloeField c = generate_floe_field(p).field;
  EXPECT_FALSE(a == c);
  EXPECT_NE(a.all_x_m().front(), c.all_x_m().front());
}

TEST(FloeFieldGenerator, FirstDrawsOfTheSeededGeneratorArePlatformIndependent) {
  // mt19937_64 is specified exactly by the standard (its 10000th output from the default seed is
  // 9981545732273789042), and uniform01 uses the top 53 bits.
  std::mt19937_64 rng;
  rng.discard(9999);
  const std::uint64_t x = rng();
  EXPECT_EQ(x, 9981545732273789042ULL);
  EXPECT_EQ(uniform01(x), static_cast<double>(x >> 11) / 9007199254740992.0);
  EXPECT_EQ(uniform01(0), 0.0);
  EXPECT_LT(uniform01(~0ULL), 1.0);
}

double class_of(double d) { return d < 1.0 + 1e-9 ? 0 : (d <= 1.5 + 1e-9 ? 1 : 2); }

TEST(FloeFieldGenerator, SizeClassesByNumberAreHonoured) {
  FloeFieldParams p;
  p.width_m = 60.0;
  p.length_m = 60.0;
  p.concentration = 0.8;
  p.size_classes = {{0.25, 1.0, 1.0}, {0.50, 1.0, 1.5}, {0.25, 1.5, 2.0}};
  p.thickness_m = 0.3;
  p.seed = 3;
  const GeneratedFloeField g = generate_floe_field(p);
  const std::vector<Polygon2> polys = outlines(g.field);
  const double n = static_cast<double>(polys.size());
  ASSERT_GT(n, 1500.0);
  double counts[3] = {0, 0, 0};
  for (const Polygon2& q : polys) {
    const double d = equivalent_diameter(q);
    ASSERT_GE(d, 1.0 - 1e-9);
    ASSERT_LE(d, 2.0 + 1e-9);
    counts[static_cast<int>(class_of(d))] += 1.0;
  }
  // Binomial sampling: sigma = sqrt(f (1 - f) / n) <= 0.013 for n > 1500; allow 4 sigma.
  const double expected[3] = {0.25, 0.50, 0.25};
  for (int k = 0; k < 3; ++k) {
    const double sigma = std::sqrt(expected[k] * (1.0 - expected[k]) / n);
    EXPECT_NEAR(counts[k] / n, expected[k], 4.0 * sigma) << "class " << k;
  }
  EXPECT_NEAR(g.stats.achieved_concentration, 0.8, 0.01);
  EXPECT_EQ(count_overlaps(polys), 0u);
}

TEST(FloeFieldGenerator, SizeClassesByAreaAreHonoured) {
  FloeFieldParams p;
  p.width_m = 60.0;
  p.length_m = 60.0;
  p.concentration = 0.6;
  p.size_classes = {{0.25, 1.0, 1.0}, {0.50, 1.0, 1.5}, {0.25, 1.5, 2.0}};
  p.size_class_basis = SizeClassBasis::kArea;
  p.seed = 11;
  const GeneratedFloeField g = generate_floe_field(p);
  const std::vector<Polygon2> polys = outlines(g.field);
  double area[3] = {0, 0, 0}, total = 0.0;
  for (const Polygon2& q : polys) {
    const double a = core::signed_area(q);
    area[static_cast<int>(class_of(equivalent_diameter(q)))] += a;
    total += a;
  }
  // Area shares fluctuate more than counts (floe areas vary); with ~1000 floes the standard
  // error of each share is below 0.015, and 0.05 is more than 3 sigma.
  EXPECT_NEAR(area[0] / total, 0.25, 0.05);
  EXPECT_NEAR(area[1] / total, 0.50, 0.05);
  EXPECT_NEAR(area[2] / total, 0.25, 0.05);
}

TEST(FloeFieldGenerator, InvalidParametersNameTheKey) {
  const auto message = [](FloeFieldParams p) -> std::string {
    try {
      p.validate();
    } catch (const core::InputError& e) {
      return e.what();
    }
    return "no error";
  };
  FloeFieldParams p;
  p.width_m = -1.0;
  EXPECT_EQ(message(p), "ice.field.width: expected a positive number, got -1");
  p = {};
  p.concentration = 0.95;
  EXPECT_NE(message(p).find("ice.field.concentration"), std::string::npos);
  p = {};
  p.size_spread = 1.0;
  EXPECT_NE(message(p).find("ice.field.size_spread"), std::string::npos);
  p = {};
  p.thickness_spread = -0.1;
  EXPECT_NE(message(p).find("ice.field.thickness_spread"), std::string::npos);
  p = {};
  p.size_classes = {{0.5, 1.0, 2.0}, {0.4, 2.0, 3.0}};
  EXPECT_NE(message(p).find("ice.field.size_classes: expected fractions that sum to 1"),
            std::string::npos);
  p.size_classes = {{0.5, 1.0, 2.0}, {0.5, 2.0, 1.5}};
  EXPECT_NE(message(p).find("ice.field.size_classes[1].max_size"), std::string::npos);
  p = {};
  p.width_m = 5.0;
  p.length_m = 5.0;
  EXPECT_NE(message(p).find("cannot hold a floe"), std::string::npos);
  EXPECT_THROW(generate_floe_field(p), core::InputError);
}

}  // namespace
}  // namespace icesim::ice
