#include "ice/active_region.hpp"

namespace icesim::ice {

ActiveRegion read_active_region(const core::ParamReader& r) {
  ActiveRegion a;
  const auto g = r.optional_child("active_region");
  if (!g) return a;
  a.enabled = true;
  a.box.name = "active";
  const std::vector<double> x = g->numbers("x"), y = g->numbers("y");
  g->require(x.size() == 2 && x[0] < x[1], "x", "[min, max] in m with min < max");
  g->require(y.size() == 2 && y[0] < y[1], "y", "[min, max] in m with min < max");
  a.box.x_min_m = x[0];
  a.box.x_max_m = x[1];
  a.box.y_min_m = y[0];
  a.box.y_max_m = y[1];
  a.update_interval_s = g->positive("update_interval", a.update_interval_s);
  return a;
}

void select_active_floes(const ActiveRegion& region, const core::Pose& vessel,
                         std::span<const double> positions_xyz, std::vector<std::uint32_t>& ids) {
  const VesselHorizontalFrame frame(vessel);
  ids.clear();
  for (std::size_t i = 0; 3 * i + 2 < positions_xyz.size(); ++i) {
    double xb = 0.0, yb = 0.0;
    frame.to_vessel(positions_xyz[3 * i], positions_xyz[3 * i + 1], xb, yb);
    if (region.box.contains(xb, yb)) ids.push_back(static_cast<std::uint32_t>(i));
  }
}

}  // namespace icesim::ice
