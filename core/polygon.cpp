#include "core/polygon.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace icesim::core {

double signed_area(std::span<const Vec2> polygon) { return area_moments(polygon).area_m2; }

Vec2 centroid(std::span<const Vec2> polygon) { return area_moments(polygon).centroid_m; }

AreaMoments area_moments(std::span<const Vec2> polygon) {
  AreaMoments m;
  const std::size_t n = polygon.size();
  if (n < 3) {
    if (n > 0) {
      Vec2 s = Vec2::Zero();
      for (const Vec2& v : polygon) s += v;
      m.centroid_m = s / static_cast<double>(n);
    }
    return m;
  }
  // Work relative to the first vertex so that far-from-origin outlines keep their precision.
  const Vec2 o = polygon[0];
  double a2 = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, syy = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = polygon[i] - o;
    const Vec2 q = polygon[(i + 1) % n] - o;
    const double c = p.x() * q.y() - q.x() * p.y();
    // Green's theorem moments of a polygon (Steger 1996, "On the calculation of arbitrary moments
    // of polygons", eqs. for m00, m10, m01, m20, m02, m11).
    a2 += c;
    sx += (p.x() + q.x()) * c;
    sy += (p.y() + q.y()) * c;
    syy += (p.x() * p.x() + p.x() * q.x() + q.x() * q.x()) * c;
    sxx += (p.y() * p.y() + p.y() * q.y() + q.y() * q.y()) * c;
    sxy += (p.x() * q.y() + 2.0 * p.x() * p.y() + 2.0 * q.x() * q.y() + q.x() * p.y()) * c;
  }
  m.area_m2 = 0.5 * a2;
  if (a2 == 0.0) {
    m.centroid_m = o;
    return m;
  }
  const Vec2 c_rel(sx / (3.0 * a2), sy / (3.0 * a2));  // = (1/6A) sum (x_i + x_i+1) c_i
  m.centroid_m = o + c_rel;
  // Parallel-axis theorem from the first vertex to the centroid.
  m.ixx_m4 = sxx / 12.0 - m.area_m2 * c_rel.y() * c_rel.y();
  m.iyy_m4 = syy / 12.0 - m.area_m2 * c_rel.x() * c_rel.x();
  m.ixy_m4 = sxy / 24.0 - m.area_m2 * c_rel.x() * c_rel.y();
  return m;
}

bool is_counter_clockwise(std::span<const Vec2> polygon) { return signed_area(polygon) > 0.0; }

void make_counter_clockwise(Polygon2& polygon) {
  if (signed_area(polygon) < 0.0) std::reverse(polygon.begin(), polygon.end());
}

bool is_convex(std::span<const Vec2> polygon, double relative_tolerance) {
  const std::size_t n = polygon.size();
  if (n < 3) return false;
  const double orientation = signed_area(polygon) >= 0.0 ? 1.0 : -1.0;
  double turning = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e1 = polygon[i] - polygon[(i + n - 1) % n];
    const Vec2 e2 = polygon[(i + 1) % n] - polygon[i];
    const double c = orientation * (e1.x() * e2.y() - e1.y() * e2.x());
    if (c < -relative_tolerance * e1.norm() * e2.norm()) return false;
    turning += std::atan2(c, e1.dot(e2));
  }
  // A convex polygon turns through exactly one revolution; a star-shaped self-intersecting
  // outline with all left turns turns through several.
  return std::abs(turning - 2.0 * std::numbers::pi) < 1e-6;
}

Polygon2 convex_hull(std::vector<Vec2> points) {
  std::sort(points.begin(), points.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  const std::size_t n = points.size();
  if (n < 3) return points;
  // Andrew's monotone chain (Andrew 1979): lower hull left to right, upper hull right to left.
  Polygon2 hull(2 * n);
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (k >= 2 && cross2(hull[k - 2], hull[k - 1], points[i]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = n - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross2(hull[k - 2], hull[k - 1], points[i]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);  // the last point repeats the first
  return hull;
}

bool contains(std::span<const Vec2> polygon, const Vec2& point) {
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[j];
    // Crossing-number test (Shimrat 1962, Algorithm 112): count edges crossed by a ray to +x.
    if ((a.y() > point.y()) != (b.y() > point.y())) {
      const double x_cross = a.x() + (point.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (point.x() < x_cross) inside = !inside;
    }
  }
  return inside;
}

void clip_half_plane(std::span<const Vec2> polygon, const Vec2& normal, double offset,
                     Polygon2& out) {
  out.clear();
  const std::size_t n = polygon.size();
  if (n == 0) return;
  // Sutherland & Hodgman (1974): walk the edges, keep inside vertices, add edge crossings.
  const Vec2* prev = &polygon[n - 1];
  double d_prev = normal.dot(*prev) - offset;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& cur = polygon[i];
    const double d_cur = normal.dot(cur) - offset;
    if ((d_prev <= 0.0) != (d_cur <= 0.0)) {
      const double t = d_prev / (d_prev - d_cur);
      out.push_back(*prev + t * (cur - *prev));
    }
    if (d_cur <= 0.0) out.push_back(cur);
    prev = &cur;
    d_prev = d_cur;
  }
}

Polygon2 scaled_about_centroid(std::span<const Vec2> polygon, double factor) {
  const Vec2 c = centroid(polygon);
  Polygon2 out;
  out.reserve(polygon.size());
  for (const Vec2& v : polygon) out.push_back(c + factor * (v - c));
  return out;
}

Polygon2 inset(std::span<const Vec2> polygon, double distance_m) {
  // For a convex polygon the erosion by a disc is the intersection of the half-planes of its
  // edges, each moved inwards by the distance.
  Polygon2 cur(polygon.begin(), polygon.end());
  Polygon2 next;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n && !cur.empty(); ++i) {
    const Vec2 e = polygon[(i + 1) % n] - polygon[i];
    const double len = e.norm();
    if (len == 0.0) continue;
    const Vec2 outward(e.y() / len, -e.x() / len);  // right-hand normal of a CCW edge
    clip_half_plane(cur, outward, outward.dot(polygon[i]) - distance_m, next);
    cur.swap(next);
  }
  if (cur.size() < 3 || signed_area(cur) <= 0.0) cur.clear();
  return cur;
}

void remove_degenerate_vertices(Polygon2& polygon, double min_edge_m, double relative_tolerance) {
  bool changed = true;
  while (changed && polygon.size() >= 3) {
    changed = false;
    const std::size_t n = polygon.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2& prev = polygon[(i + n - 1) % n];
      const Vec2& cur = polygon[i];
      const Vec2& next = polygon[(i + 1) % n];
      const Vec2 e1 = cur - prev;
      const Vec2 e2 = next - cur;
      const double c = e1.x() * e2.y() - e1.y() * e2.x();
      if (e1.norm() < min_edge_m || std::abs(c) <= relative_tolerance * e1.norm() * e2.norm()) {
        polygon.erase(polygon.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
        break;
      }
    }
  }
}

namespace {
// True when the projections of a and b on the normals of a's edges are separated.
bool separated_by_edges_of(std::span<const Vec2> a, std::span<const Vec2> b, double tolerance_m) {
  const std::size_t n = a.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e = a[(i + 1) % n] - a[i];
    const double len = e.norm();
    if (len == 0.0) continue;
    const Vec2 axis(e.y() / len, -e.x() / len);
    double a_min = INFINITY, a_max = -INFINITY, b_min = INFINITY, b_max = -INFINITY;
    for (const Vec2& v : a) {
      a_min = std::min(a_min, axis.dot(v));
      a_max = std::max(a_max, axis.dot(v));
    }
    for (const Vec2& v : b) {
      b_min = std::min(b_min, axis.dot(v));
      b_max = std::max(b_max, axis.dot(v));
    }
    if (std::min(a_max, b_max) - std::max(a_min, b_min) <= tolerance_m) return true;
  }
  return false;
}
}  // namespace

bool convex_polygons_overlap(std::span<const Vec2> a, std::span<const Vec2> b, double tolerance_m) {
  // Separating axis theorem: two convex polygons are disjoint iff some edge normal of one of
  // them separates their projections.
  return !separated_by_edges_of(a, b, tolerance_m) && !separated_by_edges_of(b, a, tolerance_m);
}

}  // namespace icesim::core
