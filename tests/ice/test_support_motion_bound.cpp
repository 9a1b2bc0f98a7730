// The support motion bound (ice/support_motion_bound.hpp): it bounds how far any support value
// of a posed body moves between two poses, and it is not much looser than |dc| + r theta.
#include <gtest/gtest.h>

#include <cmath>

#include "ice/support_motion_bound.hpp"
#include "random_shapes.hpp"

namespace icesim {
namespace {

using core::Vec3;

double support(const core::ConvexPolyhedron& shape, const core::Pose& pose, const Vec3& n) {
  double h = -1e300;
  for (const Vec3& v : shape.vertices()) h = std::max(h, pose.to_global(v).dot(n));
  return h;
}

TEST(SupportMotionBound, BoundsEverySupportChangeAndIsNearlyTight) {
  testing::Rng rng(17);
  double tightest = 0.0;  // the largest ratio of a support change to its bound
  for (int trial = 0; trial < 400; ++trial) {
    const core::ConvexPolyhedron shape = testing::random_prism(rng);
    double radius = 0.0;
    for (const Vec3& v : shape.vertices()) radius = std::max(radius, v.norm());
    core::Pose from, to;
    from.position = Vec3(rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(-1, 1));
    from.orientation = rng.rotation();
    // Rotations from 1e-6 rad to half a turn, about random axes; translations up to 0.1 m. The
    // quaternion's sign is random too: q and -q are the same rotation.
    const double angle = std::pow(10.0, rng.uniform(-6.0, std::log10(3.14)));
    const core::Quat turn(Eigen::AngleAxisd(angle, rng.unit_vector()));
    to.orientation = turn * from.orientation;
    if (rng.uniform() < 0.5) to.orientation.coeffs() *= -1.0;
    to.position = from.position + rng.uniform(0.0, 0.1) * rng.unit_vector();
    const double bound = ice::support_motion_bound_m(from, to, radius);
    const double ideal = (to.position - from.position).norm() + radius * angle;
    EXPECT_LE(bound, ideal * (1.0 + 1e-9) + 1e-12) << trial;  // 4 r sin(theta / 4) <= r theta
    for (int d = 0; d < 20; ++d) {
      const Vec3 n = rng.unit_vector();
      const double change = std::abs(support(shape, to, n) - support(shape, from, n));
      ASSERT_LE(change, bound + 1e-12) << trial << " " << d;
      tightest = std::max(tightest, change / bound);
    }
  }
  // Some direction comes close to the bound: it is not loose by a large factor.
  EXPECT_GT(tightest, 0.8);
}

TEST(SupportMotionBound, IsZeroWithoutMotionAndTheTranslationWithoutRotation) {
  core::Pose a;
  a.position = Vec3(3, -4, 0.5);
  a.orientation = core::Quat(Eigen::AngleAxisd(0.7, Vec3::UnitZ()));
  EXPECT_EQ(ice::support_motion_bound_m(a, a, 5.0), 0.0);
  core::Pose b = a;
  b.position += Vec3(0.3, 0.4, 0.0);
  EXPECT_DOUBLE_EQ(ice::support_motion_bound_m(a, b, 5.0), 0.5);
  b.orientation.coeffs() *= -1.0;  // the same rotation
  EXPECT_DOUBLE_EQ(ice::support_motion_bound_m(a, b, 5.0), 0.5);
}

}  // namespace
}  // namespace icesim
