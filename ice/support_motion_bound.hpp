#pragma once
// How far a rigid body's support values can move between two poses: the bound that lets the
// contact pipeline keep a cached separating axis without testing it again (docs/contact.md, The
// pipeline, item 2).
#include <algorithm>
#include <cmath>

#include "core/types.hpp"

namespace icesim::ice {

// The most any support value h(n) = c . n + max_v (R v) . n of a body whose vertices lie within
// radius_m of its origin c can change between the poses `from` and `to`, along any fixed unit n
// (m). It changes by at most |c1 - c0| + radius ||R1 - R0||. For unit quaternions at relative
// rotation angle theta, ||R1 - R0|| = 2 sin(theta / 2), while their chord is
// min(|q1 - q0|, |q1 + q0|) = 2 sin(theta / 4); since sin(theta / 2) <= 2 sin(theta / 4),
// ||R1 - R0|| <= 2 min(|q1 - q0|, |q1 + q0|): no trigonometric function needed.
inline double support_motion_bound_m(const core::Pose& from, const core::Pose& to,
                                     double radius_m) {
  const auto& a = from.orientation.coeffs();
  const auto& b = to.orientation.coeffs();
  const double minus = (b - a).squaredNorm();
  const double plus = (b + a).squaredNorm();
  return (to.position - from.position).norm() + 2.0 * radius_m * std::sqrt(std::min(minus, plus));
}

}  // namespace icesim::ice
