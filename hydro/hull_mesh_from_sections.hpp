#pragma once
// A closed triangle mesh of the hull from its body plan: each station's offsets resampled at fixed
// fractions of the keel-to-waterline and waterline-to-deck heights (so the waterline is a row of
// vertices), mirrored to starboard, joined station to station, closed by the deck (the line between
// the topmost offsets of both sides), the bottom (between the keel points when the bottom is flat)
// and flat end caps at the first (transom) and last (bow) station. Normals point out of the hull
// (counter-clockwise triangles seen from outside). Identical vertices (on the centreline) are
// welded and degenerate triangles dropped.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "hydro/body_plan.hpp"

namespace icesim::hydro {

struct HullMeshParams {
  int intervals_below_waterline = 12;  // per station, keel to waterline
  int intervals_above_waterline = 4;   // per station, waterline to the top offset
  Eigen::Vector3d origin_m =
      Eigen::Vector3d::Zero();  // body-plan point that becomes the mesh origin
  void validate() const;        // throws core::InputError naming mesh.<key>
};

struct HullMesh {
  std::vector<Eigen::Vector3d> vertices;      // body frame: x forward, y to port, z up (m)
  std::vector<std::array<int, 3>> triangles;  // outward normal by the right-hand rule
};

HullMesh hull_mesh_from_sections(const BodyPlan& plan, const LoadingCondition& load,
                                 const HullMeshParams& params = {});

// Enclosed volume of a closed mesh (divergence theorem).
double mesh_volume(const HullMesh& mesh);
// Volume of the closed mesh below the plane z = z0 + dz_dx * x (mesh coordinates), by clipping each
// triangle and integrating F = (0, 0, z - z_plane) whose divergence is 1 and which vanishes on the
// plane.
double mesh_volume_below(const HullMesh& mesh, double z0_m, double dz_dx);

}  // namespace icesim::hydro
