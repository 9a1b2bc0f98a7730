#include "vessel/hull_geometry.hpp"

namespace icesim::vessel {

HullGeometry::HullGeometry(core::TriangleMesh mesh, double waterline_z_m)
    : mesh_(std::move(mesh)), waterline_z_m_(waterline_z_m) {}

HullGeometry HullGeometry::from_file(const std::filesystem::path& path, double waterline_z_m,
                                     const core::Vec3& offset_m) {
  return HullGeometry(core::read_mesh(path).translated(offset_m), waterline_z_m);
}

HullGeometry HullGeometry::from_sections(const hydro::HullMesh& m, double waterline_z_m) {
  std::vector<core::Vec3> v(m.vertices.begin(), m.vertices.end());
  std::vector<core::TriangleMesh::Triangle> t;
  t.reserve(m.triangles.size());
  for (const auto& tri : m.triangles)
    t.push_back({static_cast<std::uint32_t>(tri[0]), static_cast<std::uint32_t>(tri[1]),
                 static_cast<std::uint32_t>(tri[2])});
  return HullGeometry(core::TriangleMesh(std::move(v), std::move(t)), waterline_z_m);
}

double HullGeometry::displaced_volume_m3() const {
  hydro::HullMesh m;
  m.vertices.assign(mesh_.vertices().begin(), mesh_.vertices().end());
  for (const auto& tri : mesh_.triangles())
    m.triangles.push_back(
        {static_cast<int>(tri[0]), static_cast<int>(tri[1]), static_cast<int>(tri[2])});
  return hydro::mesh_volume_below(m, waterline_z_m_, 0.0);
}

}  // namespace icesim::vessel
