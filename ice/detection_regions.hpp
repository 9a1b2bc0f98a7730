#pragma once
// Detection regions that travel with a vessel (REFERENCES.md sec. 5): axis-aligned rectangles in
// the vessel's horizontal frame (x forward, y to port, origin at the vessel's reference point),
// counting the floes whose centres lie inside. The crab-pot study uses two: `starboard` (the
// ship's length, 0 to 20 m to starboard of the centreline) and `critical` (where the gear enters
// the water, 20 m x 8 m, from the water-entry distribution of a run without ice).
#include <span>
#include <string>
#include <vector>

#include "core/param_reader.hpp"
#include "core/types.hpp"

namespace icesim::ice {

struct DetectionRegion {
  std::string name;  // the output is `floes_in_<name>`
  double x_min_m = 0.0, x_max_m = 0.0;
  double y_min_m = 0.0, y_max_m = 0.0;

  // True if the horizontal point (x, y), in the vessel's horizontal frame, lies in the rectangle
  // (boundaries included).
  bool contains(double x, double y) const {
    return x >= x_min_m && x <= x_max_m && y >= y_min_m && y <= y_max_m;
  }
};

// Reads `regions: [{name, x: [min, max], y: [min, max]}, ...]`; names must be unique identifiers
// (letters, digits, underscore) because they become dataset names.
std::vector<DetectionRegion> read_detection_regions(const core::ParamReader& r);

// counts[k] = number of floes i whose centre (positions_xyz[3i], positions_xyz[3i+1]) lies inside
// region k, the floe centres being
// transformed into the vessel's horizontal frame by the vessel's position and yaw only (roll and
// pitch do not move a region on the sea surface). counts.size() == regions.size().
void count_floes_in_regions(std::span<const DetectionRegion> regions, const core::Pose& vessel,
                            std::span<const double> positions_xyz, std::span<double> counts);

// Yaw (rad) of a body-to-global rotation: the heading of the body x axis projected on the
// horizontal plane.
double horizontal_yaw_rad(const core::Quat& q);

// Global horizontal positions -> the vessel's horizontal frame, by its position and yaw only
// (roll and pitch do not move a region on the sea surface).
class VesselHorizontalFrame {
 public:
  explicit VesselHorizontalFrame(const core::Pose& vessel);
  // (x, y) in the vessel frame of the global horizontal point (gx, gy).
  void to_vessel(double gx, double gy, double& x, double& y) const {
    const double dx = gx - x0_, dy = gy - y0_;
    x = c_ * dx + s_ * dy;  // rotate the offset by -psi
    y = -s_ * dx + c_ * dy;
  }

 private:
  double c_, s_, x0_, y0_;
};

}  // namespace icesim::ice
