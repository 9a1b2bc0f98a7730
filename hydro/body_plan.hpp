#pragma once
// Hull sections (a body plan) and the loading condition for strip theory.
//
// Body frame of the body plan: x forward from the aft perpendicular (AP), y half-breadth (to port,
// the hull is symmetric), z up from the keel (baseline). Each station is an offset table of (z, y)
// pairs from the keel to above the waterline. File formats (YAML and CSV) are documented in
// docs/strip_theory.md.
#include <limits>
#include <string>
#include <vector>

namespace icesim::hydro {

struct Station {
  double x_m = 0.0;         // from the aft perpendicular, forward positive
  std::vector<double> z_m;  // above the keel, strictly increasing
  std::vector<double> y_m;  // half-breadth at z_m, >= 0
  // Half-breadth at height z (linear between offsets); z outside the table throws core::InputError.
  double half_breadth_at(double z) const;
};

struct BodyPlan {
  std::vector<Station> stations;  // strictly increasing x
  // Length between perpendiculars; <= 0 means "last station x minus first station x".
  double lpp_m = 0.0;
  double length_m() const;
  // Throws core::InputError naming `source` (a file name or "body_plan") and the station.
  void validate(const std::string& source = "body_plan") const;
};

// Reads a body plan from a YAML (.yaml, .yml) or CSV (.csv) file, chosen by extension. Errors are
// core::InputError naming file, line (and column for YAML) and what was expected.
BodyPlan load_body_plan(const std::string& path);
BodyPlan load_body_plan_yaml(const std::string& path);
BodyPlan load_body_plan_csv(const std::string& path);

// Loading condition. Angles none; lengths in metres from the AP (x) and from the keel (z).
struct LoadingCondition {
  double draught_m = 0.0;  // at mid-length (x = Lpp/2), keel to waterline
  double trim_m = 0.0;     // draught at AP minus draught at FP (positive: trimmed by the stern)
  double mass_kg = 0.0;    // 0: equal to the displaced mass rho * volume
  double lcg_m = std::numeric_limits<double>::quiet_NaN();  // NaN: at the centre of buoyancy
  double kg_m = 0.0;  // centre of gravity above the keel (required, > 0)
  // Radii of gyration about the centre of gravity; NaN: 0.35 B (roll), 0.25 Lpp (pitch, yaw), the
  // usual first estimates (e.g. Journee & Massie 2001, section 8.x).
  double roll_radius_of_gyration_m = std::numeric_limits<double>::quiet_NaN();
  double pitch_radius_of_gyration_m = std::numeric_limits<double>::quiet_NaN();
  double yaw_radius_of_gyration_m = std::numeric_limits<double>::quiet_NaN();
  double water_depth_m = std::numeric_limits<double>::infinity();  // strip theory needs deep water
  double water_density_kg_m3 = 1025.0;
  double gravity_m_s2 = 9.81;
  // Throws core::InputError naming loading.<key>.
  void validate() const;
  // Local draught at x (linear trim over the length lpp).
  double draught_at(double x_m, double lpp_m) const {
    return draught_m + trim_m * (0.5 - x_m / lpp_m);
  }
};

}  // namespace icesim::hydro
