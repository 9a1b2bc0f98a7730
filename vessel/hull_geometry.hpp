#pragma once
// The hull as the contact pipeline sees it: a closed triangle mesh in the vessel's body frame
// (origin at the hydrodynamic reference point, x forward, y to port, z up) and the still-water
// waterline height in that frame. From an STL/OBJ file (core::read_mesh) or from the body plan
// (hydro::hull_mesh_from_sections).
#include <filesystem>
#include <memory>

#include "core/triangle_mesh.hpp"
#include "hydro/hull_mesh_from_sections.hpp"

namespace icesim::vessel {

class HullGeometry {
 public:
  HullGeometry() = default;
  HullGeometry(core::TriangleMesh mesh, double waterline_z_m);
  static HullGeometry from_file(const std::filesystem::path& path, double waterline_z_m,
                                const core::Vec3& offset_m = core::Vec3::Zero());
  static HullGeometry from_sections(const hydro::HullMesh& mesh, double waterline_z_m);

  const core::TriangleMesh& mesh() const { return mesh_; }
  double waterline_z_m() const { return waterline_z_m_; }
  bool empty() const { return mesh_.triangle_count() == 0; }
  // Displaced volume below the waterline at rest (m^3), for checks against the database.
  double displaced_volume_m3() const;

 private:
  core::TriangleMesh mesh_;
  double waterline_z_m_ = 0.0;
};

}  // namespace icesim::vessel
