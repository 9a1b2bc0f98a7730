#pragma once
// An ice floe as a convex polygonal prism of uniform density. The body frame has its origin at the
// centre of mass (mid-thickness above the outline's centroid), z up through the thickness, and
// the outline lying in horizontal planes at z = -thickness/2 (bottom) and +thickness/2 (top).
#include <span>
#include <vector>

#include "core/polygon.hpp"
#include "core/triangle_mesh.hpp"
#include "core/types.hpp"

namespace icesim::ice {

class FloeShape {
 public:
  // The outline may be given anywhere and in either orientation; it is made counter-clockwise and
  // moved so that its centroid is the origin (the original centroid is kept, see
  // outline_centroid_m()). Throws core::InputError for a non-convex or degenerate outline or a
  // non-positive thickness or density.
  FloeShape(std::span<const core::Vec2> outline_m, double thickness_m, double density_kg_m3);

  // The outline in the body frame (counter-clockwise, centroid at the origin).
  const core::Polygon2& outline_m() const { return outline_; }
  // Where the outline's centroid was in the coordinates the outline was given in.
  const core::Vec2& outline_centroid_m() const { return centroid_; }
  double thickness_m() const { return thickness_; }
  double density_kg_m3() const { return density_; }

  double waterplane_area_m2() const { return moments_.area_m2; }
  // Floe size as used throughout icesim: the equivalent diameter sqrt(4 A / pi).
  double equivalent_diameter_m() const;
  double volume_m3() const { return moments_.area_m2 * thickness_; }
  double mass_kg() const { return density_ * volume_m3(); }
  // Inertia tensor about the centre of mass in the body frame, analytic from the outline's
  // second moments (see floe_shape.cpp).
  core::Mat3 inertia_kg_m2() const;

  // Archimedes: a freely floating prism sinks to rho_ice / rho_w of its thickness.
  double free_floating_draught_m(double water_density_kg_m3) const {
    return density_ / water_density_kg_m3 * thickness_;
  }
  // Height of the centre of mass above still water when floating freely (negative: below).
  double free_floating_centre_height_m(double water_density_kg_m3) const {
    return 0.5 * thickness_ - free_floating_draught_m(water_density_kg_m3);
  }

  // The closed, outward-oriented prism surface in the body frame: bottom vertices 0..n-1, top
  // vertices n..2n-1, caps fanned from vertex 0, each side quad split into two triangles.
  core::TriangleMesh mesh() const;

 private:
  core::Polygon2 outline_;
  core::Vec2 centroid_;
  double thickness_;
  double density_;
  core::AreaMoments moments_;  // of the body-frame outline (centroid at the origin)
};

}  // namespace icesim::ice
