#pragma once
// Lookahead-based line-of-sight guidance over a polyline of waypoints (Fossen 2011, Handbook,
// sec. 10.3.2; Lekkas & Fossen 2012/2014): for the active segment p_k -> p_k+1 with path angle
// alpha_k = atan2(dy, dx), along-track s and cross-track e of the position,
//   s = (x - x_k) cos a + (y - y_k) sin a,   e = -(x - x_k) sin a + (y - y_k) cos a,
//   psi_d = alpha_k + atan(-e / Delta)       (Delta: lookahead distance, m)
// The next segment becomes active when the along-track distance left is below the acceptance
// radius (Fossen 2011 eq. 10.62 uses a circle of acceptance; the along-track test also switches
// when the ship passes the waypoint off the path).
#include <cstddef>
#include <vector>

namespace icesim::vessel {

struct WaypointGuidanceParams {
  std::vector<double> x_m, y_m;  // waypoints in the global frame; empty: no guidance
  double lookahead_m = 100.0;    // Delta
  double acceptance_radius_m = 50.0;
  void validate() const;  // throws core::InputError naming waypoints.<key>
  bool enabled() const { return x_m.size() >= 2; }
};

struct LosResult {
  double desired_heading_rad = 0.0;
  double cross_track_m = 0.0;
  double along_track_remaining_m = 0.0;  // to the end of the active segment
};

// LOS for segment `segment` (0 .. n-2).
LosResult line_of_sight(const WaypointGuidanceParams& p, std::size_t segment, double x_m,
                        double y_m);
// The segment that should be active at (x, y), starting from `segment` (advances at most to the
// last segment).
std::size_t advance_segment(const WaypointGuidanceParams& p, std::size_t segment, double x_m,
                            double y_m);

}  // namespace icesim::vessel
