#include "ice/detection_regions.hpp"

#include <cctype>
#include <cmath>
#include <set>

namespace icesim::ice {

namespace {

bool is_identifier(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

}  // namespace

std::vector<DetectionRegion> read_detection_regions(const core::ParamReader& r) {
  std::vector<DetectionRegion> out;
  std::set<std::string> names;
  for (const core::ParamReader& g : r.optional_list("regions")) {
    DetectionRegion d;
    d.name = g.string("name");
    g.require(is_identifier(d.name), "name", "letters, digits and underscores");
    g.require(names.insert(d.name).second, "name", "a name not used by another region");
    const std::vector<double> x = g.numbers("x"), y = g.numbers("y");
    g.require(x.size() == 2 && x[0] < x[1], "x", "[min, max] in m with min < max");
    g.require(y.size() == 2 && y[0] < y[1], "y", "[min, max] in m with min < max");
    d.x_min_m = x[0];
    d.x_max_m = x[1];
    d.y_min_m = y[0];
    d.y_max_m = y[1];
    out.push_back(d);
  }
  return out;
}

double horizontal_yaw_rad(const core::Quat& q) {
  const core::Vec3 ex = q * core::Vec3::UnitX();
  return std::atan2(ex.y(), ex.x());
}

VesselHorizontalFrame::VesselHorizontalFrame(const core::Pose& vessel)
    : x0_(vessel.position.x()), y0_(vessel.position.y()) {
  const double psi = horizontal_yaw_rad(vessel.orientation.normalized());
  c_ = std::cos(psi);
  s_ = std::sin(psi);
}

void count_floes_in_regions(std::span<const DetectionRegion> regions, const core::Pose& vessel,
                            std::span<const double> positions_xyz, std::span<double> counts) {
  const VesselHorizontalFrame frame(vessel);
  for (double& n : counts) n = 0.0;
  for (std::size_t i = 0; 3 * i + 2 < positions_xyz.size(); ++i) {
    double xb = 0.0, yb = 0.0;
    frame.to_vessel(positions_xyz[3 * i], positions_xyz[3 * i + 1], xb, yb);
    for (std::size_t k = 0; k < regions.size(); ++k)
      if (regions[k].contains(xb, yb)) counts[k] += 1.0;
  }
}

}  // namespace icesim::ice
