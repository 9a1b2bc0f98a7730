#pragma once
// The winch at the top end: it hauls the cable in (positive speed) or pays it out (negative)
// by changing the unstretched length of the top segment. When the top segment gets shorter
// than remove_fraction of its nominal length, the node below it is taken into the winch and
// the two top segments merge; when paying out past insert_fraction, a new node is inserted.
#include <string>

namespace icesim::gear {

struct WinchParams {
  bool enabled = false;
  double speed_m_s = 0.0;  // unstretched length per second; > 0 hauls in
  double start_time_s = 0.0;
  double remove_fraction = 0.5;  // merge the top segment below this share of nominal length
  double insert_fraction = 1.5;  // split it above this share (paying out)
  int minimum_segments = 1;      // hauling stops (and the run is told) at this many segments

  void validate(const std::string& key) const;
  // Rate of change of the top segment's unstretched length at time t (m/s).
  double length_rate(double t) const { return (enabled && t >= start_time_s) ? -speed_m_s : 0.0; }
};

// The top segment merged with the one below when the node between them is removed: the new
// unstretched length keeps the strain of the lower segment, so tension below is continuous.
//   l_new = |x2 - x0| / (1 + e1),  e1 = |x2 - x1| / l1 - 1   (strain of the lower segment)
double merged_unstretched_length(double chord_m, double lower_stretched_m,
                                 double lower_unstretched_m);

}  // namespace icesim::gear
