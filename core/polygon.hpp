#pragma once
// Two-dimensional polygon utilities for floe outlines and waterplanes. A polygon is a sequence of
// vertices without repetition of the first; counter-clockwise (positive signed area) is the
// convention everywhere in icesim. Functions that need scratch memory take output buffers so hot
// loops can reuse them without allocating.
#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

namespace icesim::core {

using Vec2 = Eigen::Vector2d;
using Polygon2 = std::vector<Vec2>;

// Second moments of area about the centroid (m^4): ixx = integral of y^2 dA (about the x axis),
// iyy = integral of x^2 dA, ixy = integral of x*y dA (the product of area, not negated).
struct AreaMoments {
  double area_m2 = 0.0;  // signed: positive for counter-clockwise outlines
  Vec2 centroid_m = Vec2::Zero();
  double ixx_m4 = 0.0;
  double iyy_m4 = 0.0;
  double ixy_m4 = 0.0;
};

// z component of (b - a) x (c - a): positive when a, b, c turn left.
inline double cross2(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

double signed_area(std::span<const Vec2> polygon);
Vec2 centroid(std::span<const Vec2> polygon);
// Area, centroid and centroidal second moments in one pass (Green's theorem; see polygon.cpp).
AreaMoments area_moments(std::span<const Vec2> polygon);

bool is_counter_clockwise(std::span<const Vec2> polygon);
// Reverses the vertex order of a clockwise polygon in place.
void make_counter_clockwise(Polygon2& polygon);

// True when the polygon is convex and winds exactly once in either direction; collinear vertices
// are accepted. relative_tolerance scales the allowed negative turn by the two edge lengths.
bool is_convex(std::span<const Vec2> polygon, double relative_tolerance = 1e-9);

// Convex hull by Andrew's monotone chain (Andrew 1979), counter-clockwise, collinear points
// dropped. Fewer than three distinct points give the distinct points themselves.
Polygon2 convex_hull(std::vector<Vec2> points);

// Point-in-polygon by the crossing-number rule (any simple polygon). Points exactly on an edge
// may go either way.
bool contains(std::span<const Vec2> polygon, const Vec2& point);

// Sutherland-Hodgman (1974) clip of a convex polygon by the half-plane normal . x <= offset.
// Writes the result into out (cleared first); out must not alias polygon.
void clip_half_plane(std::span<const Vec2> polygon, const Vec2& normal, double offset,
                     Polygon2& out);

// The polygon scaled by factor about its centroid (factor in (0, 1] shrinks it).
Polygon2 scaled_about_centroid(std::span<const Vec2> polygon, double factor);

// A convex, counter-clockwise polygon with every edge moved inwards by distance_m (the Minkowski
// erosion by a disc). Empty when the polygon collapses.
Polygon2 inset(std::span<const Vec2> polygon, double distance_m);

// Removes vertices closer than min_edge_m to their predecessor and vertices whose turn is below
// relative_tolerance (|cross| <= tol * |e1| * |e2|), in place.
void remove_degenerate_vertices(Polygon2& polygon, double min_edge_m,
                                double relative_tolerance = 1e-12);

// Separating-axis test for two convex polygons: true when their interiors overlap by more than
// tolerance_m along every edge normal of both polygons.
bool convex_polygons_overlap(std::span<const Vec2> a, std::span<const Vec2> b,
                             double tolerance_m = 0.0);

}  // namespace icesim::core
