#pragma once
// Added mass of thin ice floes from closed-form potential-flow values for flat plates and discs.
// A floe of waterplane area A_wp is treated as a disc of equivalent radius R = sqrt(A_wp / pi)
// (heave, roll, pitch) and, for horizontal motion, as a vertical plate of the floe's draught d
// spanning its equivalent diameter D = 2R (strip theory). The values are diagonal in the body axes.
//
// Unbounded-fluid values (Newman 1977, "Marine Hydrodynamics", table 4.2 and sec. 4.13):
//   disc of radius R moving normal to itself:         A33 = (8/3) rho R^3
//   disc rotating about a diameter:                   A44 = A55 = (16/45) rho R^5
//   2-D flat plate of half-width b normal to itself:  A' = rho pi b^2 per unit length (table 4.1)
// A floating floe sees only the lower half-space. At high frequency the free surface acts as
// phi = 0, so the floe and its mirror image form the "double body" above, and the floating
// body gets half of its added mass: free_surface_factor = 0.5 (the default). factor = 1 gives
// Newman's unbounded-fluid values. Horizontal motion: the double body of a side of draught d is a
// plate of half-width d, so A11 = A22 = factor * rho pi d^2 D. Yaw: a disc turning about its axis
// displaces no fluid in potential flow, A66 = 0.
#include "core/types.hpp"

namespace icesim::hydro {

struct FloeAddedMassParams {
  bool enabled = true;               // added_mass.enabled
  double free_surface_factor = 0.5;  // added_mass.free_surface_factor, 0 .. 1

  void validate() const;  // throws core::InputError naming added_mass.<key>
};

// Diagonal added mass in the body frame: translations (kg) and rotations (kg m^2).
struct FloeAddedMass {
  core::Vec3 translation_kg = core::Vec3::Zero();
  core::Vec3 rotation_kg_m2 = core::Vec3::Zero();
};

FloeAddedMass thin_floe_added_mass(double waterplane_area_m2, double draught_m,
                                   double water_density_kg_m3, const FloeAddedMassParams& p);

}  // namespace icesim::hydro
