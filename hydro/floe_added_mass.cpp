#include "hydro/floe_added_mass.hpp"

#include <cmath>
#include <string>

#include "core/errors.hpp"

namespace icesim::hydro {

void FloeAddedMassParams::validate() const {
  if (!(free_surface_factor >= 0.0 && free_surface_factor <= 1.0))
    throw core::InputError("added_mass.free_surface_factor: expected a number in [0, 1], got " +
                           std::to_string(free_surface_factor));
}

FloeAddedMass thin_floe_added_mass(double waterplane_area_m2, double draught_m,
                                   double water_density_kg_m3, const FloeAddedMassParams& p) {
  FloeAddedMass a;
  if (!p.enabled) return a;
  const double rho = water_density_kg_m3;
  const double f = p.free_surface_factor;
  const double r = std::sqrt(waterplane_area_m2 / M_PI);  // equivalent radius
  const double d = draught_m;
  // Strip theory over the span 2R of 2-D plates of half-width d (Newman 1977, table 4.1).
  const double a_h = f * rho * M_PI * d * d * (2.0 * r);
  a.translation_kg = core::Vec3(a_h, a_h, f * (8.0 / 3.0) * rho * r * r * r);  // Newman table 4.2
  const double a_r = f * (16.0 / 45.0) * rho * std::pow(r, 5);                 // Newman table 4.2
  a.rotation_kg_m2 = core::Vec3(a_r, a_r, 0.0);
  return a;
}

}  // namespace icesim::hydro
