#pragma once
// A closed triangle mesh: shared vertices and counter-clockwise (seen from outside) index
// triples. Mass properties follow from the divergence theorem; STL and Wavefront OBJ files are
// read and written here. Every reading failure is a core::InputError naming the file and line.
#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "core/types.hpp"

namespace icesim::core {

struct MeshMassProperties {
  double volume_m3 = 0.0;
  Vec3 centroid_m = Vec3::Zero();
  // Inertia tensor about the centroid per unit density (m^5): multiply by density for kg m^2.
  // Conventional sign: off-diagonal entries are minus the products of inertia.
  Mat3 inertia_per_density_m5 = Mat3::Zero();
};

class TriangleMesh {
 public:
  using Triangle = std::array<std::uint32_t, 3>;

  TriangleMesh() = default;
  // Throws core::InputError when an index is out of range or a triangle repeats a vertex.
  TriangleMesh(std::vector<Vec3> vertices, std::vector<Triangle> triangles);

  const std::vector<Vec3>& vertices() const { return vertices_; }
  const std::vector<Triangle>& triangles() const { return triangles_; }
  std::size_t vertex_count() const { return vertices_.size(); }
  std::size_t triangle_count() const { return triangles_.size(); }

  // Unit normal by the right-hand rule (outward for a correctly oriented closed mesh).
  Vec3 triangle_normal(std::size_t t) const;
  double triangle_area_m2(std::size_t t) const;
  std::vector<Vec3> normals() const;
  std::vector<double> triangle_areas_m2() const;
  double surface_area_m2() const;

  // True when every edge is shared by exactly two triangles that traverse it in opposite
  // directions (closed, consistently oriented, manifold).
  bool is_closed() const;

  MeshMassProperties mass_properties() const;
  double volume_m3() const { return mass_properties().volume_m3; }
  Vec3 centroid_m() const { return mass_properties().centroid_m; }
  // Inertia tensor about the centroid for a uniform density (kg m^2).
  Mat3 inertia_kg_m2(double density_kg_m3) const {
    return density_kg_m3 * mass_properties().inertia_per_density_m5;
  }

  // A copy with every vertex moved by offset.
  TriangleMesh translated(const Vec3& offset) const;

 private:
  std::vector<Vec3> vertices_;
  std::vector<Triangle> triangles_;
};

// STL: binary and ASCII are told apart by the binary size rule (84 + 50 n bytes) and the
// "solid" keyword. Coincident vertices are merged exactly so the mesh shares vertices.
TriangleMesh read_stl(const std::filesystem::path& path);
TriangleMesh read_obj(const std::filesystem::path& path);
// By extension (.stl or .obj, case-insensitive).
TriangleMesh read_mesh(const std::filesystem::path& path);

// Writing failures are core::RunError.
void write_stl_ascii(const std::filesystem::path& path, const TriangleMesh& mesh,
                     const std::string& solid_name = "icesim");
void write_stl_binary(const std::filesystem::path& path, const TriangleMesh& mesh);
void write_obj(const std::filesystem::path& path, const TriangleMesh& mesh);

}  // namespace icesim::core
