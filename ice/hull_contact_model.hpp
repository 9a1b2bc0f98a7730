#pragma once
// A rigid hull for ice contact: its body-frame triangle mesh (triangles counter-clockwise seen from
// the water, so normals point into the water), a bounding sphere, and a uniform grid of triangle
// bounding boxes in the body frame so that the triangles near a floe are found in O(1) however
// large the mesh (a 10 000-triangle hull). Also the per-triangle (panel) load accumulators:
// normal and tangential impulse and shear work, the inputs of hull-wear (Archard) estimates.
#include <cstdint>
#include <vector>

#include "core/triangle_mesh.hpp"
#include "core/types.hpp"

namespace icesim::ice {

// What one hull panel (triangle) has received from the ice since the start of the run. The
// integrals are rectangle rules over the accepted steps: the force at each accepted state times
// the step.
struct PanelLoads {
  double normal_impulse_n_s = 0.0;              // sum |Fn| dt
  double tangential_impulse_n_s = 0.0;          // sum |Ft| dt
  core::Vec3 impulse_n_s = core::Vec3::Zero();  // sum F dt, global frame, force on the hull
  double shear_work_j = 0.0;                    // sum |Ft| |v_slip| dt (Archard's frictional work)
  double peak_normal_force_n = 0.0;
  std::uint64_t contact_steps = 0;  // accepted steps with this panel in contact
};

class HullContactModel {
 public:
  // target_triangles_per_cell sets the grid resolution (cells ~ triangles / target).
  explicit HullContactModel(core::TriangleMesh mesh_body_frame,
                            double target_triangles_per_cell = 4.0);

  const core::TriangleMesh& mesh() const { return mesh_; }
  std::size_t triangle_count() const { return mesh_.triangle_count(); }
  const core::Vec3& sphere_centre_body_m() const { return centre_; }
  double sphere_radius_m() const { return radius_m_; }
  const core::Vec3& vertex(std::uint32_t t, int k) const {
    return mesh_.vertices()[mesh_.triangles()[t][k]];
  }

  // Appends to out the triangles whose bounding box overlaps the axis-aligned box
  // [lo, hi] (body frame), each once, in ascending order. `stamp` is a per-triangle scratch array
  // (size triangle_count(), zero-initialised by the caller once) and `stamp_value` a number not
  // used before with this array; out and stamp are the caller's (per thread), so this is const
  // and allocation-free once out has grown.
  void query(const core::Vec3& lo, const core::Vec3& hi, std::vector<std::uint32_t>& out,
             std::vector<std::uint32_t>& stamp, std::uint32_t stamp_value) const;

  std::vector<PanelLoads>& panel_loads() { return loads_; }
  const std::vector<PanelLoads>& panel_loads() const { return loads_; }

 private:
  int cell_index(int ix, int iy, int iz) const { return (iz * ny_ + iy) * nx_ + ix; }
  core::TriangleMesh mesh_;
  core::Vec3 centre_ = core::Vec3::Zero();
  double radius_m_ = 0.0;
  std::vector<double> box_lo_, box_hi_;  // 3 per triangle
  core::Vec3 grid_lo_ = core::Vec3::Zero();
  double cell_m_ = 1.0;
  int nx_ = 1, ny_ = 1, nz_ = 1;
  std::vector<std::uint32_t> cell_start_, cell_items_;
  std::vector<PanelLoads> loads_;
};

}  // namespace icesim::ice
