#include "core/convex_polyhedron.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "core/errors.hpp"

namespace icesim::core {

namespace {

// Any unit vector perpendicular to n.
Vec3 any_perpendicular(const Vec3& n) {
  const Vec3 t = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return n.cross(t).normalized();
}

}  // namespace

ConvexPolyhedron ConvexPolyhedron::from_prism(const std::vector<Eigen::Vector2d>& polygon_ccw,
                                              double z_bottom_m, double z_top_m) {
  const int n = static_cast<int>(polygon_ccw.size());
  if (n < 3 || 2 * n > kMaxPolyVertices || n + 2 > kMaxPolyFaces || 3 * n > kMaxPolyEdges) {
    throw InputError("prism.polygon: expected 3 to " + std::to_string(kMaxPolyVertices / 2) +
                     " vertices, got " + std::to_string(n));
  }
  if (!(z_top_m > z_bottom_m)) {
    throw InputError("prism.thickness: expected a positive number, got " +
                     std::to_string(z_top_m - z_bottom_m));
  }
  ConvexPolyhedron p;
  p.vertices_.reserve(2 * n);
  for (int i = 0; i < n; ++i)
    p.vertices_.emplace_back(polygon_ccw[i].x(), polygon_ccw[i].y(), z_bottom_m);
  for (int i = 0; i < n; ++i)
    p.vertices_.emplace_back(polygon_ccw[i].x(), polygon_ccw[i].y(), z_top_m);
  p.face_start_.push_back(0);
  // Bottom (seen from below: reversed order) and top faces.
  p.face_normals_.push_back(-Vec3::UnitZ());
  p.face_offsets_.push_back(-z_bottom_m);
  for (int i = n - 1; i >= 0; --i) p.face_vertices_.push_back(i);
  p.face_start_.push_back(static_cast<int>(p.face_vertices_.size()));
  p.face_normals_.push_back(Vec3::UnitZ());
  p.face_offsets_.push_back(z_top_m);
  for (int i = 0; i < n; ++i) p.face_vertices_.push_back(n + i);
  p.face_start_.push_back(static_cast<int>(p.face_vertices_.size()));
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    const Eigen::Vector2d e = polygon_ccw[j] - polygon_ccw[i];
    const double len = e.norm();
    // Outward normal of a counter-clockwise polygon edge is the edge rotated by -90 degrees.
    const Vec3 nrm(e.y() / len, -e.x() / len, 0.0);
    if (!(len > 0.0)) throw InputError("prism.polygon: repeated vertex " + std::to_string(j));
    p.face_normals_.push_back(nrm);
    p.face_offsets_.push_back(nrm.dot(p.vertices_[i]));
    for (int v : {i, j, n + j, n + i}) p.face_vertices_.push_back(v);
    p.face_start_.push_back(static_cast<int>(p.face_vertices_.size()));
  }
  // Convexity and orientation: every vertex lies inside every side plane.
  for (int f = 2; f < p.num_faces(); ++f) {
    for (const Vec3& v : p.vertices_) {
      if (p.face_normals_[f].dot(v) - p.face_offsets_[f] >
          1e-9 * (1.0 + std::abs(p.face_offsets_[f]))) {
        throw InputError("prism.polygon: expected a convex counter-clockwise polygon");
      }
    }
  }
  p.finish();
  p.prism_sides_ = n;
  p.prism_z_bottom_m_ = z_bottom_m;
  p.prism_z_top_m_ = z_top_m;
  return p;
}

ConvexPolyhedron ConvexPolyhedron::from_points(const std::vector<Vec3>& points) {
  // Brute-force hull (O(n^4), construction only): every vertex triple whose plane has all points on
  // one side spans a face plane. Robust for the small vertex counts of floes and hull blocks.
  std::vector<Vec3> pts;
  double scale = 0.0;
  for (const Vec3& q : points) scale = std::max(scale, q.cwiseAbs().maxCoeff());
  const double tol = 1e-9 * std::max(scale, 1e-12);
  for (const Vec3& q : points) {
    bool dup = false;
    for (const Vec3& r : pts) dup = dup || (q - r).norm() <= tol;
    if (!dup) pts.push_back(q);
  }
  const int n = static_cast<int>(pts.size());
  if (n < 4) throw InputError("polyhedron.vertices: expected at least 4 distinct points");
  if (n > 4 * kMaxPolyVertices) throw InputError("polyhedron.vertices: too many points");
  std::vector<Vec3> normals;
  std::vector<double> offsets;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      for (int k = j + 1; k < n; ++k) {
        Vec3 nrm = (pts[j] - pts[i]).cross(pts[k] - pts[i]);
        const double len = nrm.norm();
        if (len <= tol * scale) continue;
        nrm /= len;
        const double off = nrm.dot(pts[i]);
        double smax = -1e300, smin = 1e300;
        for (const Vec3& q : pts) {
          const double s = nrm.dot(q) - off;
          smax = std::max(smax, s);
          smin = std::min(smin, s);
        }
        if (smin >= -tol && smax > tol) {
          nrm = -nrm;
        } else if (!(smax <= tol && smin < -tol)) {
          continue;  // points on both sides, or all coplanar
        }
        const double o = nrm.dot(pts[i]);
        bool known = false;
        for (std::size_t f = 0; f < normals.size() && !known; ++f) {
          known = normals[f].dot(nrm) > 1.0 - 1e-9 && std::abs(offsets[f] - o) <= 10 * tol;
        }
        if (!known) {
          normals.push_back(nrm);
          offsets.push_back(o);
        }
      }
    }
  }
  if (normals.size() < 4) throw InputError("polyhedron.vertices: points are coplanar");
  if (normals.size() > static_cast<std::size_t>(kMaxPolyFaces)) {
    throw InputError("polyhedron.vertices: hull has more than " + std::to_string(kMaxPolyFaces) +
                     " faces");
  }
  // Keep only points on some face (hull vertices), then order each face's vertices.
  std::vector<int> index(n, -1);
  ConvexPolyhedron p;
  for (int i = 0; i < n; ++i) {
    for (std::size_t f = 0; f < normals.size(); ++f) {
      if (std::abs(normals[f].dot(pts[i]) - offsets[f]) <= 10 * tol) {
        index[i] = static_cast<int>(p.vertices_.size());
        p.vertices_.push_back(pts[i]);
        break;
      }
    }
  }
  if (p.num_vertices() > kMaxPolyVertices) {
    throw InputError("polyhedron.vertices: hull has more than " + std::to_string(kMaxPolyVertices) +
                     " vertices");
  }
  p.face_start_.push_back(0);
  for (std::size_t f = 0; f < normals.size(); ++f) {
    std::vector<int> on;
    Vec3 c = Vec3::Zero();
    for (int i = 0; i < p.num_vertices(); ++i) {
      if (std::abs(normals[f].dot(p.vertices_[i]) - offsets[f]) <= 10 * tol) {
        on.push_back(i);
        c += p.vertices_[i];
      }
    }
    c /= static_cast<double>(on.size());
    const Vec3 u = any_perpendicular(normals[f]);
    const Vec3 w = normals[f].cross(u);
    std::sort(on.begin(), on.end(), [&](int a, int b) {
      const Vec3 da = p.vertices_[a] - c, db = p.vertices_[b] - c;
      return std::atan2(da.dot(w), da.dot(u)) < std::atan2(db.dot(w), db.dot(u));
    });
    p.face_normals_.push_back(normals[f]);
    p.face_offsets_.push_back(offsets[f]);
    p.face_vertices_.insert(p.face_vertices_.end(), on.begin(), on.end());
    p.face_start_.push_back(static_cast<int>(p.face_vertices_.size()));
  }
  p.finish();
  return p;
}

void ConvexPolyhedron::finish() {
  for (int f = 0; f < num_faces(); ++f) {
    const int* fv = face_begin(f);
    const int m = face_size(f);
    for (int k = 0; k < m; ++k) {
      const int a = std::min(fv[k], fv[(k + 1) % m]);
      const int b = std::max(fv[k], fv[(k + 1) % m]);
      const std::array<std::uint8_t, 2> e{static_cast<std::uint8_t>(a),
                                          static_cast<std::uint8_t>(b)};
      if (std::find(edges_.begin(), edges_.end(), e) == edges_.end()) edges_.push_back(e);
    }
  }
  if (num_edges() > kMaxPolyEdges) throw InputError("polyhedron: too many edges");
  for (const auto& e : edges_) {
    const Vec3 d = (vertices_[e[1]] - vertices_[e[0]]).normalized();
    bool known = false;
    for (const Vec3& k : edge_dirs_) known = known || std::abs(k.dot(d)) > 1.0 - 1e-9;
    if (!known) edge_dirs_.push_back(d);
  }
  if (static_cast<int>(edge_dirs_.size()) > kMaxPolyEdgeDirections) {
    throw InputError("polyhedron: too many distinct edge directions");
  }
  centre_ = Vec3::Zero();
  for (const Vec3& v : vertices_) centre_ += v;
  centre_ /= static_cast<double>(vertices_.size());
  radius_m_ = 0.0;
  for (const Vec3& v : vertices_) radius_m_ = std::max(radius_m_, (v - centre_).norm());
}

double ConvexPolyhedron::surface_area_m2() const {
  double area = 0.0;
  for (int f = 0; f < num_faces(); ++f) {
    // Vector area of a planar polygon, (1/2) sum v_k x v_k+1, along the face normal.
    const int* fv = face_begin(f);
    const int m = face_size(f);
    Vec3 a2 = Vec3::Zero();
    for (int k = 0; k < m; ++k) a2 += vertices_[fv[k]].cross(vertices_[fv[(k + 1) % m]]);
    area += 0.5 * std::abs(a2.dot(face_normals_[f]));
  }
  return area;
}

void ConvexPolyhedron::transform_into(const Pose& pose, PosedPolyhedron& out) const {
  const Mat3 r = pose.orientation.toRotationMatrix();
  const Vec3& t = pose.position;
  out.shape = this;
  out.num_vertices = num_vertices();
  out.num_faces = num_faces();
  out.num_edge_dirs = static_cast<int>(edge_dirs_.size());
  for (int i = 0; i < out.num_vertices; ++i) {
    const Vec3 g = r * vertices_[i] + t;
    out.x[i] = g.x();
    out.y[i] = g.y();
    out.z[i] = g.z();
  }
  for (int f = 0; f < out.num_faces; ++f) {
    out.face_normal[f] = r * face_normals_[f];
    out.face_offset[f] = face_offsets_[f] + out.face_normal[f].dot(t);  // n.(R v + t)
  }
  for (int e = 0; e < out.num_edge_dirs; ++e) out.edge_dir[e] = r * edge_dirs_[e];
  out.centre = r * centre_ + t;
  out.radius_m = radius_m_;
  out.ring_vertices = prism_sides_ > 0 ? prism_sides_ : out.num_vertices;
  out.prism_sides = prism_sides_;
  out.extrude =
      prism_sides_ > 0 ? Vec3(r.col(2) * (prism_z_top_m_ - prism_z_bottom_m_)) : Vec3::Zero();
}

}  // namespace icesim::core
