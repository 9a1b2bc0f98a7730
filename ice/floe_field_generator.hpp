#pragma once
// Generation of a broken-ice field: convex floes of prescribed sizes covering a prescribed area
// fraction of a rectangle, without overlaps, reproducible from a seed. Method (docs/ice_field.md):
// sample the floe sizes, tile the rectangle with a power (Laguerre) diagram whose cell areas are
// the floe areas divided by the concentration (weights found by damped Newton iteration on the
// semi-discrete optimal-transport problem), then shrink each cell about its centroid to the floe
// area. Shrinking a convex cell about an interior point keeps it inside the cell, so floes never
// overlap.
#include <cstdint>
#include <vector>

#include "ice/floe_field.hpp"

namespace icesim::ice {

// A size class: this fraction of the floes has equivalent diameters uniform in [min, max].
struct FloeSizeClass {
  double fraction = 1.0;
  double min_size_m = 1.0;
  double max_size_m = 1.0;
};

// What a size class's fraction counts: the number of floes or their area (ice cover).
enum class SizeClassBasis { kNumber, kArea };

// Floe size is the equivalent diameter D = sqrt(4 A / pi) of the floe's horizontal outline
// (a square of side a has D = 1.128 a). The field is [0, width] x [0, length] in global x, y.
struct FloeFieldParams {
  double width_m = 300.0;      // ice.field.width (x extent)
  double length_m = 300.0;     // ice.field.length (y extent)
  double concentration = 0.5;  // ice.field.concentration: area fraction, 0.01 .. 0.90
  double floe_size_m = 10.0;   // ice.field.floe_size: nominal equivalent diameter
  double size_spread = 0.2;    // ice.field.size_spread: sizes uniform in D (1 -/+ spread)
  std::vector<FloeSizeClass> size_classes;  // ice.field.size_classes: replaces the two above
  SizeClassBasis size_class_basis = SizeClassBasis::kNumber;  // ice.field.size_class_basis
  double thickness_m = 0.5;       // ice.field.thickness: nominal thickness
  double thickness_spread = 0.2;  // ice.field.thickness_spread: uniform in t (1 -/+ spread)
  std::uint64_t seed = 1;         // ice.field.seed

  // Throws core::InputError naming the key (ice.field.<key>) for a value out of range.
  void validate() const;
};

struct FloeFieldStats {
  std::size_t floe_count = 0;
  double target_concentration = 0.0;
  double achieved_concentration = 0.0;  // total floe area / field area
  double mean_size_m = 0.0;             // equivalent diameters of the generated floes
  double std_size_m = 0.0;
  double min_size_m = 0.0;
  double max_size_m = 0.0;
  double mean_thickness_m = 0.0;
  // Floes left smaller than sampled because their cell did not reach its target area (the
  // shrink factor is capped at 0.98 to keep a gap), plus floes dropped because their cell came
  // out empty; zero when the Newton iteration converged.
  std::size_t undersized_count = 0;
  int newton_iterations = 0;
  double max_relative_cell_area_error = 0.0;  // |cell area - target| / target, worst cell
};

struct GeneratedFloeField {
  FloeField field;
  FloeFieldStats stats;
};

// Throws core::InputError (via params.validate()) for invalid parameters.
GeneratedFloeField generate_floe_field(const FloeFieldParams& params);

// The generator's random numbers: the top 53 bits of a std::mt19937_64 draw as a double in
// [0, 1) (identical on every platform, unlike std::uniform_real_distribution).
double uniform01(std::uint64_t raw_draw);

}  // namespace icesim::ice
