#include "vessel/waypoint_guidance.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace icesim::vessel {

void WaypointGuidanceParams::validate() const {
  if (x_m.size() != y_m.size()) throw core::InputError("waypoints: expected [x, y] pairs");
  if (x_m.size() == 1) throw core::InputError("waypoints: expected at least two waypoints");
  for (std::size_t i = 0; i + 1 < x_m.size(); ++i) {
    if (std::hypot(x_m[i + 1] - x_m[i], y_m[i + 1] - y_m[i]) <= 0)
      throw core::InputError("waypoints[" + std::to_string(i + 1) +
                             "]: repeats the previous waypoint");
  }
  if (!(lookahead_m > 0)) throw core::InputError("waypoints.lookahead: expected > 0");
  if (!(acceptance_radius_m >= 0))
    throw core::InputError("waypoints.acceptance_radius: expected >= 0");
}

LosResult line_of_sight(const WaypointGuidanceParams& p, std::size_t k, double x, double y) {
  const double dx = p.x_m[k + 1] - p.x_m[k];
  const double dy = p.y_m[k + 1] - p.y_m[k];
  const double alpha = std::atan2(dy, dx);
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  // Along- and cross-track errors (Fossen 2011 eq. 10.55)
  const double s = (x - p.x_m[k]) * ca + (y - p.y_m[k]) * sa;
  const double e = -(x - p.x_m[k]) * sa + (y - p.y_m[k]) * ca;
  LosResult r;
  r.cross_track_m = e;
  r.along_track_remaining_m = std::hypot(dx, dy) - s;
  // Lookahead-based steering (Fossen 2011 eq. 10.73; Lekkas & Fossen 2012)
  r.desired_heading_rad = alpha + std::atan(-e / p.lookahead_m);
  return r;
}

std::size_t advance_segment(const WaypointGuidanceParams& p, std::size_t k, double x, double y) {
  const std::size_t last = p.x_m.size() - 2;
  while (k < last && line_of_sight(p, k, x, y).along_track_remaining_m < p.acceptance_radius_m) ++k;
  return k;
}

}  // namespace icesim::vessel
