#pragma once
// The wetted part of a closed triangle mesh under the instantaneous incident-wave surface, as
// quadrature points for pressure integration.
//
// Clipping: each vertex carries its submerged depth s = eta(x, y) - z (wet where s > 0). Along an
// edge s is taken as linear, so the waterline crosses the edge at the fraction s_a / (s_a - s_b);
// the wet part of a triangle is then a triangle or a quadrilateral (split into two triangles),
// which keep the parent's orientation. In calm water (eta = 0) the clipping is exact.
//
// Quadrature: the symmetric 3-point rule with points at barycentric (2/3, 1/6, 1/6) and weights
// 1/3 (Strang & Fix 1973, "An Analysis of the Finite Element Method", table 4.1; Dunavant 1985,
// degree 2). It integrates polynomials of degree 2 exactly: the hydrostatic force (p linear) and
// moment (p times a linear lever arm) over flat panels are exact.
#include <cstddef>
#include <span>

#include "core/triangle_mesh.hpp"
#include "core/types.hpp"

namespace icesim::hydro {

// Output arrays for quadrature points: position and vector weight (area / 3 times the outward
// unit normal), so that integral of -p n dS = -sum_q p_q w_q.
struct QuadratureSink {
  std::span<double> x, y, z, wx, wy, wz;
};

// Most quadrature points one triangle can produce (quadrilateral: two triangles of three points).
inline constexpr std::size_t kMaxPointsPerTriangle = 6;

// Writes the quadrature points of the wet part of triangle (a, b, c) (counter-clockwise seen from
// outside) at index `at` of the sink; returns how many were written (0, 3 or 6).
std::size_t clip_wet_triangle(const core::Vec3& a, const core::Vec3& b, const core::Vec3& c,
                              double sa, double sb, double sc, const QuadratureSink& sink,
                              std::size_t at);

// Splits every triangle into m x m similar triangles, m = ceil(the mesh's longest edge /
// max_edge_m) for all triangles alike, sharing vertices (edge points are computed symmetrically so
// neighbours agree bit for bit). The closed, oriented mesh stays closed and oriented; max_edge_m <=
// 0 returns the mesh unchanged.
core::TriangleMesh refine_mesh(const core::TriangleMesh& mesh, double max_edge_m);

// Volume below the still-water plane z = 0 and the integral of (-z) over it, for a mesh placed
// at `pose` (calm-water hydrostatics; divergence theorem over the wetted surface).
struct SubmergedMoments {
  double volume_m3 = 0.0;
  double depth_integral_m4 = 0.0;  // integral over the submerged volume of (-z) dV
};
SubmergedMoments calm_water_submerged(const core::TriangleMesh& mesh, const core::Pose& pose);

}  // namespace icesim::hydro
