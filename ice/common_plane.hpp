#pragma once
// Common-plane contact detection between convex polyhedra (Hopkins' common plane; the fast
// common-plane idea of Nezami et al. 2004, "A fast contact detection algorithm for 3-D discrete
// element method", Computers and Geotechnics 31:575-587) and between a convex body and one hull
// triangle. The common plane's normal n (from A to B) maximises the gap
//   g(n) = min_{b in B} n.b - max_{a in A} n.a,
// so that for separated bodies g > 0, and for overlapping bodies -g is the overlap depth d (the
// minimum translation distance, the same quantity GJK/EPA returns). The plane lies midway between
// the two support planes. The contact area is the intersection of the two bodies' sections by the
// common plane (Hopkins: the bodies' edges clipped against the plane), the contact point its
// centroid. Everything runs in fixed-capacity stack buffers: no allocation.
#include <span>

#include "core/convex_polyhedron.hpp"
#include "core/polygon.hpp"
#include "core/types.hpp"

namespace icesim::ice {

struct CommonPlaneResult {
  bool in_contact = false;
  double depth_m = 0.0;  // overlap d > 0 in contact; otherwise -gap (<= 0) or 0 if unknown
  // When separated, normal is the separating axis found and -depth_m the gap along it.
  double area_m2 = 0.0;                     // contact area A_c projected on the common plane
  core::Vec3 normal = core::Vec3::UnitX();  // unit, from A to B (the push on B is +normal)
  core::Vec3 point = core::Vec3::Zero();    // centroid of the contact region, on the plane
  double plane_offset_m = 0.0;              // the common plane is {x : normal . x = offset}
  int panel = -1;                           // hull triangle hit (body-vs-triangle only)
};

struct CommonPlaneOptions {
  // Warm start considers only candidate normals within this angle of the previous normal (cosine).
  double warm_cone_cos = 0.9;  // about 26 degrees
  // The contact region of two near-rectangular sections (the side contact of two level floes)
  // from their four tighter edge lines instead of the general clip: the same region up to
  // round-off (docs/contact.md, Contact area and point). Off only to compare the two.
  bool near_rectangle_region = true;
};

// The instruction sets the kernels are compiled for. common_plane() and common_plane_triangle()
// use the best one the CPU has; all give the same results bit for bit (the same operations in the
// same order, no fused multiply-add), so a run does not depend on the machine.
enum class NarrowphaseIsa { kBaseline, kAvx };
bool narrowphase_isa_available(NarrowphaseIsa isa);
NarrowphaseIsa narrowphase_isa();  // the one in use on this CPU
const char* narrowphase_isa_name(NarrowphaseIsa isa);

// Body A against body B. With warm_normal (the previous step's common-plane normal, A to B) the
// search is restricted to candidate normals near it: near-O(1) per step for a persisting contact.
CommonPlaneResult common_plane(const core::PosedPolyhedron& a, const core::PosedPolyhedron& b,
                               const core::Vec3* warm_normal = nullptr,
                               const CommonPlaneOptions& options = {});
// The same with the kernels of a given instruction set (tests); throws core::RunError if this CPU
// cannot run them.
CommonPlaneResult common_plane(const core::PosedPolyhedron& a, const core::PosedPolyhedron& b,
                               const core::Vec3* warm_normal, const CommonPlaneOptions& options,
                               NarrowphaseIsa isa);

// Hull triangle (A, vertices counter-clockwise seen from the water side, so that its outward
// normal points into the water) against a convex body B. The common-plane normal is the
// triangle's outward normal (per-triangle common plane), the plane lies midway between the
// triangle's plane and B's deepest point, and the contact area is B's section by that plane
// clipped to the triangle, so a floe spanning several panels splits its area between them. A body
// wholly behind the triangle's plane is not in contact (it belongs to panels on another side).
CommonPlaneResult common_plane_triangle(const core::Vec3& t0, const core::Vec3& t1,
                                        const core::Vec3& t2, int panel,
                                        const core::PosedPolyhedron& b);
CommonPlaneResult common_plane_triangle(const core::Vec3& t0, const core::Vec3& t1,
                                        const core::Vec3& t2, int panel,
                                        const core::PosedPolyhedron& b, NarrowphaseIsa isa);

// The contact region's intersection of two convex polygons on its own, for tests: a and b
// counter-clockwise points (u, w) of the plane basis, at most kMaxPolygonIntersectionInput each
// (else core::RunError). With near_rectangle_path, a pair of near-rectangular quads takes the
// path the contact region takes (used_it says whether it applied); without, always the general
// clip (Sutherland-Hodgman).
inline constexpr int kMaxPolygonIntersectionInput = core::kMaxPolyVertices + core::kMaxPolyEdges;
core::Polygon2 convex_polygon_intersection(std::span<const core::Vec2> a,
                                           std::span<const core::Vec2> b, bool near_rectangle_path,
                                           bool& used_it, NarrowphaseIsa isa);

}  // namespace icesim::ice
