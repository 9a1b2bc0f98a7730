#pragma once
// Sections cut at a waterline and the hull's hydrostatics integrated over the stations
// (trapezoidal rule in x; areas and moments of each section are exact for its polygonal offsets).
// Standard naval-architecture definitions, e.g. Rawson & Tupper, "Basic Ship Theory", ch. 3-4;
// Journee & Massie 2001, section 2.x.
#include <vector>

#include "hydro/body_plan.hpp"

namespace icesim::hydro {

// The submerged starboard half of a station at a waterline height above the keel.
struct SubmergedSection {
  std::vector<double> y_m;    // keel (first) to waterline (last), half-breadths >= 0
  std::vector<double> z_m;    // relative to the waterline (<= 0); empty when the keel is dry
  double area_m2 = 0.0;       // full (both sides) submerged area
  double centroid_z_m = 0.0;  // centroid relative to the waterline (<= 0)
  double waterline_half_breadth_m = 0.0;
};

// Throws core::InputError if the offsets end below the waterline.
SubmergedSection submerged_section(const Station& station, double waterline_above_keel_m);

struct HullHydrostatics {
  double volume_m3 = 0.0;
  double lcb_m = 0.0;  // x of the centre of buoyancy from AP
  double kb_m = 0.0;   // centre of buoyancy above the keel
  double waterplane_area_m2 = 0.0;
  double lcf_m = 0.0;                 // x of the centre of flotation from AP
  double waterplane_it_m4 = 0.0;      // transverse second moment of the waterplane
  double waterplane_il_lcf_m4 = 0.0;  // longitudinal second moment about the centre of flotation
  double bmt_m = 0.0;                 // I_T / volume
  double bml_m = 0.0;                 // I_L / volume
  double max_half_breadth_m = 0.0;    // at the waterline
};

HullHydrostatics hull_hydrostatics(const BodyPlan& plan, const LoadingCondition& load);

}  // namespace icesim::hydro
