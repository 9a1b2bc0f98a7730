#pragma once
// The part of a vertical prism below a plane: exact volume and centroid, for the small-floe
// ("local plane") hydrostatics of hydro/floe_hydrodynamics.
//
// The prism is a convex counter-clockwise outline (x, y) extruded over z in [-t/2, t/2] (the floe's
// body frame); the wet part is where s0 + g . r > 0 (s the depth below the plane, linear). With
// g_z < 0 the wet part of each vertical column is z < zeta(x, y), so its wet height is the linear
// h(x, y) = zeta + t/2 clamped to [0, t]. Splitting the outline at h = 0 and h = t (two half-plane
// clips of a convex polygon) turns every integral into one of a linear or quadratic polynomial over
// a polygon, which the polygon's moments up to degree 2 give exactly (Green's theorem; Steger 1996,
// "On the calculation of arbitrary moments of polygons", TR FGBV-96-05, eqs. 11-16). g_z > 0 (an
// upside-down floe) is the mirror image in z; a plane parallel to the prism's axis is tilted by
// 1e-9 so the clamp stays finite.
#include <cstddef>
#include <span>

#include "core/types.hpp"

namespace icesim::hydro {

struct PrismBelowPlane {
  double volume_m3 = 0.0;
  core::Vec3 centroid_m = core::Vec3::Zero();  // of the wet volume (zero when dry)
};

// ox, oy: the outline (n >= 3 vertices); scratch: at least 2 (n + 2) doubles each for the clipped
// polygons (no allocation here).
PrismBelowPlane prism_below_plane(std::span<const double> ox, std::span<const double> oy,
                                  double half_thickness_m, double s0_m, const core::Vec3& g,
                                  std::span<double> scratch_x, std::span<double> scratch_y);

}  // namespace icesim::hydro
