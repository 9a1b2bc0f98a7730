#pragma once
// The ice field's active region (docs/floes.md, "Active region"): a rectangle that travels with
// the vessel, like the detection regions. Only the floes whose centres lie inside are simulated
// (hydrodynamics, contact, rigid-body dynamics); the others are dormant and drift at the field's
// drift velocity, as the undisturbed far field does on average. The set is re-selected every
// update interval at the end of a step, so within a step the right-hand side is smooth.
//
// Why it is valid: the ice loads on the hull come from the floes near it; a floe far ahead meets
// the ship only after the region has reached it, and a floe far behind or to the side is out of
// the ship's reach. The region must hold the floes the ship disturbs plus the distance the field
// moves in one update interval; tests/ice/test_active_region.cpp checks that a region large
// enough leaves the hull force unchanged.
#include <cstdint>
#include <span>
#include <vector>

#include "core/param_reader.hpp"
#include "core/types.hpp"
#include "ice/detection_regions.hpp"

namespace icesim::ice {

struct ActiveRegion {
  bool enabled = false;
  DetectionRegion box;             // x, y in the vessel's horizontal frame (m)
  double update_interval_s = 1.0;  // re-selection period (s)
};

// Reads `active_region: {x: [min, max], y: [min, max], update_interval: s}` (absent: disabled).
ActiveRegion read_active_region(const core::ParamReader& r);

// The ids (ascending) of the floes whose centres lie inside the region for the given vessel pose
// (position and yaw, as count_floes_in_regions).
void select_active_floes(const ActiveRegion& region, const core::Pose& vessel,
                         std::span<const double> positions_xyz, std::vector<std::uint32_t>& ids);

}  // namespace icesim::ice
