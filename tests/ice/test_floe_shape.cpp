#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/errors.hpp"
#include "ice/floe_shape.hpp"

namespace icesim::ice {
namespace {

using core::Mat3;
using core::Polygon2;
using core::Vec2;
using core::Vec3;

void expect_matrix_near(const Mat3& a, const Mat3& b, double tol) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(a(i, j), b(i, j), tol) << "entry " << i << j;
  }
}

TEST(FloeShape, SquareFloeAgainstClosedForm) {
  const double a = 10.0, h = 0.5, rho = 900.0;
  const FloeShape f(Polygon2{{0, 0}, {a, 0}, {a, a}, {0, a}}, h, rho);
  const double m = rho * a * a * h;
  EXPECT_NEAR(f.waterplane_area_m2(), a * a, 1e-12 * a * a);
  EXPECT_NEAR(f.volume_m3(), a * a * h, 1e-12 * a * a);
  EXPECT_NEAR(f.mass_kg(), m, 1e-12 * m);
  // Cuboid about its centre: I_xx = I_yy = m (a^2 + h^2)/12, I_zz = m a^2 / 6.
  Mat3 e = Mat3::Zero();
  e(0, 0) = e(1, 1) = m * (a * a + h * h) / 12.0;
  e(2, 2) = m * a * a / 6.0;
  expect_matrix_near(f.inertia_kg_m2(), e, 1e-12 * e(2, 2));
  EXPECT_NEAR(f.equivalent_diameter_m(), std::sqrt(4.0 * a * a / std::numbers::pi), 1e-12);
  EXPECT_NEAR((f.outline_centroid_m() - Vec2(a / 2, a / 2)).norm(), 0.0, 1e-12);
  // Archimedes: draught rho_i / rho_w h; 900/1025 * 0.5 = 0.43902... m.
  EXPECT_NEAR(f.free_floating_draught_m(1025.0), 0.5 * 900.0 / 1025.0, 1e-15);
  EXPECT_NEAR(f.free_floating_centre_height_m(1025.0), 0.25 - 0.5 * 900.0 / 1025.0, 1e-15);
}

TEST(FloeShape, IrregularFloeAnalyticInertiaMatchesMeshIntegration) {
  // A convex heptagon given clockwise and far from the origin: the floe reorients and centres it.
  Polygon2 outline;
  const double radii[7] = {5.0, 6.5, 4.2, 5.8, 7.1, 4.9, 6.0};
  for (int k = 6; k >= 0; --k) {
    const double t = 2.0 * std::numbers::pi * k / 7.0 + 0.1 * k * k / 7.0;
    outline.emplace_back(1000.0 + radii[k] * std::cos(t), -250.0 + 0.6 * radii[k] * std::sin(t));
  }
  Polygon2 hull = core::convex_hull(outline);
  std::reverse(hull.begin(), hull.end());  // clockwise input
  const double h = 1.3, rho = 917.0;
  const FloeShape f(hull, h, rho);
  EXPECT_TRUE(core::is_counter_clockwise(f.outline_m()));
  EXPECT_NEAR(core::centroid(f.outline_m()).norm(), 0.0, 1e-12);

  const core::TriangleMesh mesh = f.mesh();
  EXPECT_TRUE(mesh.is_closed());
  EXPECT_EQ(mesh.triangle_count(), 4 * f.outline_m().size() - 4);
  const core::MeshMassProperties mp = mesh.mass_properties();
  // The mesh integration (Eberly 2002) and the prism formula are independent routes to the
  // same exact values; agreement to 1e-12 relative is rounding only.
  EXPECT_NEAR(mp.volume_m3, f.volume_m3(), 1e-12 * f.volume_m3());
  EXPECT_NEAR(mp.centroid_m.norm(), 0.0, 1e-12);
  const Mat3 analytic = f.inertia_kg_m2();
  expect_matrix_near(mesh.inertia_kg_m2(rho), analytic, 1e-12 * analytic.norm());
  EXPECT_GT(std::abs(analytic(0, 1)), 1e-3 * analytic.norm());  // a non-trivial product term
  // Caps at -h/2 and +h/2 carry the waterplane area each.
  double up = 0.0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    up += mesh.triangle_area_m2(t) * std::max(0.0, mesh.triangle_normal(t).z());
  }
  EXPECT_NEAR(up, f.waterplane_area_m2(), 1e-12 * up);
}

TEST(FloeShape, InvalidFloesAreRejected) {
  const Polygon2 sq{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_THROW(FloeShape(sq, 0.0, 900.0), core::InputError);
  EXPECT_THROW(FloeShape(sq, 0.5, -1.0), core::InputError);
  EXPECT_THROW(FloeShape(Polygon2{{0, 0}, {1, 0}}, 0.5, 900.0), core::InputError);
  const Polygon2 l_shape{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  EXPECT_THROW(FloeShape(l_shape, 0.5, 900.0), core::InputError);
}

}  // namespace
}  // namespace icesim::ice
