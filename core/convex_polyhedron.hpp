#pragma once
// A convex polyhedron in its body frame (vertices, outward face planes, edges, distinct edge
// directions) and its posed copy in the global frame. The posed copy has fixed capacity and is
// filled without allocation, so the contact loop can re-pose floes every step.
#include <array>
#include <cstdint>
#include <vector>

#include "core/types.hpp"

namespace icesim::core {

inline constexpr int kMaxPolyVertices = 64;
inline constexpr int kMaxPolyFaces = 64;
inline constexpr int kMaxPolyEdges = 96;
inline constexpr int kMaxPolyEdgeDirections = 96;

struct PosedPolyhedron;

class ConvexPolyhedron {
 public:
  // 3-D convex hull of a point set (body frame). Interior and duplicate points are dropped.
  // Throws InputError if the points are fewer than 4, coplanar, or exceed the capacity.
  static ConvexPolyhedron from_points(const std::vector<Vec3>& points);
  // A convex polygon (counter-clockwise seen from +z, body-frame x-y) extruded between
  // z_bottom_m and z_top_m: the floe shape. O(n), no hull computation.
  static ConvexPolyhedron from_prism(const std::vector<Eigen::Vector2d>& polygon_ccw,
                                     double z_bottom_m, double z_top_m);

  int num_vertices() const { return static_cast<int>(vertices_.size()); }
  int num_faces() const { return static_cast<int>(face_normals_.size()); }
  int num_edges() const { return static_cast<int>(edges_.size()); }
  const std::vector<Vec3>& vertices() const { return vertices_; }
  const std::vector<Vec3>& face_normals() const { return face_normals_; }    // unit, outward
  const std::vector<double>& face_offsets() const { return face_offsets_; }  // n . x = offset
  // Vertex indices of face f, counter-clockwise seen from outside.
  const int* face_begin(int f) const { return face_vertices_.data() + face_start_[f]; }
  int face_size(int f) const { return face_start_[f + 1] - face_start_[f]; }
  const std::vector<std::array<std::uint8_t, 2>>& edges() const { return edges_; }
  const std::vector<Vec3>& edge_directions() const { return edge_dirs_; }  // unit, distinct
  const Vec3& centre() const { return centre_; }          // mean of the vertices (inside the body)
  double bounding_radius_m() const { return radius_m_; }  // about centre()
  double surface_area_m2() const;                         // sum of the face areas
  // Made by from_prism: vertices 0..n-1 are the bottom ring at z_bottom, n..2n-1 the top ring
  // directly above at z_top. 0 for a general polyhedron.
  int prism_sides() const { return prism_sides_; }
  double prism_z_bottom_m() const { return prism_z_bottom_m_; }
  double prism_z_top_m() const { return prism_z_top_m_; }

  // Writes the vertices, face normals, edge directions and centre in the global frame.
  void transform_into(const Pose& pose, PosedPolyhedron& out) const;

 private:
  void finish();  // edges, edge directions, centre and radius from vertices and faces
  std::vector<Vec3> vertices_;
  std::vector<Vec3> face_normals_;
  std::vector<double> face_offsets_;
  std::vector<int> face_start_;
  std::vector<int> face_vertices_;
  std::vector<std::array<std::uint8_t, 2>> edges_;
  std::vector<Vec3> edge_dirs_;
  Vec3 centre_ = Vec3::Zero();
  double radius_m_ = 0.0;
  int prism_sides_ = 0;
  double prism_z_bottom_m_ = 0.0, prism_z_top_m_ = 0.0;
};

// Global-frame copy: vertex coordinates as structure of arrays for the support-function loops.
struct PosedPolyhedron {
  const ConvexPolyhedron* shape = nullptr;  // topology (edges) lives in the body-frame shape
  int num_vertices = 0;
  int num_faces = 0;
  int num_edge_dirs = 0;
  alignas(32) std::array<double, kMaxPolyVertices> x{};
  alignas(32) std::array<double, kMaxPolyVertices> y{};
  alignas(32) std::array<double, kMaxPolyVertices> z{};
  std::array<Vec3, kMaxPolyFaces> face_normal;
  std::array<double, kMaxPolyFaces> face_offset{};  // face_normal[f] . x = face_offset[f]
  std::array<Vec3, kMaxPolyEdgeDirections> edge_dir;
  Vec3 centre = Vec3::Zero();
  double radius_m = 0.0;
  // A prism (shape->prism_sides() > 0): the top ring is the bottom ring moved by `extrude`
  // (R (0, 0, z_top - z_bottom)), so a support value over all vertices is the bottom ring's plus
  // max(0, n . extrude): half the work. Equal to the all-vertex loop up to round-off.
  int ring_vertices = 0;  // bottom-ring vertices searched by max_dot/min_dot (all if not a prism)
  // shape->prism_sides(), copied so that the kernels need not read the shape (memory traffic at
  // N = 100 000 floes).
  int prism_sides = 0;
  Vec3 extrude = Vec3::Zero();

  Vec3 vertex(int i) const { return Vec3(x[i], y[i], z[i]); }
  // max over vertices of n . v (the support value) and min of the same. Two interleaved
  // accumulators break the compare dependency chain (the loops are the narrowphase's hot spot).
  double max_dot(const Vec3& n) const {
    const double nx = n.x(), ny = n.y(), nz = n.z();
    double m0 = -1e300, m1 = -1e300;
    int i = 0;
    const int num = ring_vertices;
    for (; i + 1 < num; i += 2) {
      const double s0 = nx * x[i] + ny * y[i] + nz * z[i];
      const double s1 = nx * x[i + 1] + ny * y[i + 1] + nz * z[i + 1];
      m0 = s0 > m0 ? s0 : m0;
      m1 = s1 > m1 ? s1 : m1;
    }
    if (i < num) {
      const double s0 = nx * x[i] + ny * y[i] + nz * z[i];
      m0 = s0 > m0 ? s0 : m0;
    }
    const double e = nx * extrude.x() + ny * extrude.y() + nz * extrude.z();
    return (m0 > m1 ? m0 : m1) + (e > 0.0 ? e : 0.0);
  }
  double min_dot(const Vec3& n) const {
    const double nx = n.x(), ny = n.y(), nz = n.z();
    double m0 = 1e300, m1 = 1e300;
    int i = 0;
    const int num = ring_vertices;
    for (; i + 1 < num; i += 2) {
      const double s0 = nx * x[i] + ny * y[i] + nz * z[i];
      const double s1 = nx * x[i + 1] + ny * y[i + 1] + nz * z[i + 1];
      m0 = s0 < m0 ? s0 : m0;
      m1 = s1 < m1 ? s1 : m1;
    }
    if (i < num) {
      const double s0 = nx * x[i] + ny * y[i] + nz * z[i];
      m0 = s0 < m0 ? s0 : m0;
    }
    const double e = nx * extrude.x() + ny * extrude.y() + nz * extrude.z();
    return (m0 < m1 ? m0 : m1) + (e < 0.0 ? e : 0.0);
  }
};

}  // namespace icesim::core
