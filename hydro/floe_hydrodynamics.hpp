#pragma once
// Hydrodynamic forces on many rigid ice floes at once (FhSim ice model; REFERENCES.md sec. 3):
//   F = F_p + F_v,   F_p = -integral over S_wet of p n dS + sum_j A_ij a_j,
//   F_v = 0.5 rho C_d A_d |v_w - v_i| (v_w - v_i)  (Morison drag)
// p = rho g (-z) + p_dyn is the undisturbed incident pressure (hydrostatics plus Froude-Krylov),
// S_wet the part of the floe's closed mesh below the instantaneous incident surface (clipped per
// triangle, hydro/wetted_surface.hpp), A the thin-floe added mass (hydro/floe_added_mass.hpp) and
// a the undisturbed water acceleration at the floe's centre (the diffraction approximation, valid
// while the floe is smaller than about 1/5 of the wavelength). Weight, Coriolis terms and contact
// are the ice-field block's business.
//
// Drag (docs/floes.md): the relative velocity v_w - v_i is taken at the centre of mass, with v_w
// the incident-wave velocity plus current there. Its horizontal part (body x, y) meets
//   form drag on the sides:   0.5 rho C_d (W d) |u_r| u_r,  W the outline's width across the flow,
//                             d the floe's free-floating draught (projected submerged side area);
//   skin friction underneath: 0.5 rho C_f A_wp |u_r| u_r  (ice-ocean stress, McPhee 1980);
// its vertical part meets form drag on the bottom 0.5 rho C_dz A_wp |w_r| w_r. Roll and pitch
// rates meet the same bottom drag integrated over strips of the equivalent disc (radius R):
//   M_x = -0.5 rho C_dz |p| p integral |y|^3 dA = -0.5 rho C_dz (8/15) R^5 |p| p,
// and yaw the skin friction integrated over the disc, M_z = -0.5 rho C_f (2 pi / 5) R^5 |r| r.
//
// Two models of F_p (hydro_model, docs/floes.md):
//   panel (default): the pressure integral above over the clipped panel mesh, kinematics at every
//     quadrature point;
//   local_plane (small floes, kL << 1): per floe one batch of kinematics at the nominal centre of
//     buoyancy B (SeaState::surface_patch): elevation eta_c and slope s of the surface above it,
//     the water acceleration a and the gradient J of a_z. The prism is clipped by the tangent plane
//     z = eta_c + s . (x - x_c) (exact volume V and centroid r_B, hydro/prism_below_plane.hpp) and
//       F = rho V (a + g e_z),   M = r_B x F + rho V (<y J.r>, -<x J.r>, 0),
//     the Froude-Krylov force of a small body in the linear pressure field grad p = -rho (a + g
//     e_z) (Morison inertia; DNV-RP-C205 sec. 6.2, Newman 1977 ch. 4), the last term the moment of
//     the variation a_z + J . r over the waterplane (second moments of the outline).
//     waterplane_average (default) weights each wave component by the average over the floe's
//     equivalent disc (radius R, u = k R): eta_c and a by 2 J1(u)/u (the disc average of
//     e^{i k.x}), s and J by 8 J2(u)/u^2 (its first moment, d/du (J1(u)/u) = -J2(u)/u;
//     Abramowitz & Stegun 1964, 9.1.27), both 1 - O(u^2): components shorter than the floe no
//     longer tilt and heave it as if it were a point, as the pressure integral would not.
//     Against the pressure integral the errors are O((kL)^2) from the curvature of the surface
//     over the floe (square: sinc(kL/2) = 1 - (kL)^2/24; the disc filter cancels most of it) and
//     O((kd)^2) from the depth decay over the draught; in calm water it is exact.
// The diffraction and drag terms are the same in both models (local_plane takes the water
// velocity and acceleration at B instead of the centre of mass).
//
// Batch evaluation (panel): all floes' mesh vertices go to one WaterKinematics::elevation() call
// and all quadrature points plus the floe centres to one kinematics() call. Workspaces are
// allocated once; compute() allocates nothing.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/polygon.hpp"
#include "core/triangle_mesh.hpp"
#include "core/types.hpp"
#include "core/water_kinematics.hpp"
#include "hydro/floe_added_mass.hpp"

namespace icesim::hydro {

class SeaState;

enum class FloeHydroModel { panel, local_plane };

struct FloeHydroParams {
  FloeHydroModel model = FloeHydroModel::panel;  // hydro_model: panel | local_plane
  double drag_coefficient = 1.0;                 // drag_coefficient: C_d, sides, horizontal flow
  double vertical_drag_coefficient = 1.0;        // vertical_drag_coefficient: C_dz, bottom
  double skin_friction_coefficient = 0.0055;  // skin_friction_coefficient: C_f, bottom, horizontal
  double panel_size_m = 2.0;  // panel_size: longest panel edge after refinement (0: mesh as is)
  bool froude_krylov = true;  // wave_pressure: dynamic pressure p_dyn (false: hydrostatics only)
  bool diffraction = true;    // diffraction: the sum_j A_ij a_j term
  bool waterplane_average = true;  // waterplane_average: local_plane's equivalent-disc filter
  FloeAddedMassParams added_mass;

  void validate() const;  // throws core::InputError naming the key
};

// One floe as the hydrodynamics sees it: the closed outward mesh and the horizontal outline, both
// in the body frame (origin at the centre of mass), and the floe's mass.
struct FloeHydroGeometry {
  core::TriangleMesh mesh;
  core::Polygon2 outline_m;
  double thickness_m = 0.0;
  double mass_kg = 0.0;
};

class FloeHydrodynamics {
 public:
  FloeHydrodynamics(const core::WaterKinematics& water, FloeHydroParams params);

  // Adds a floe; returns its index. The mesh is refined to the panel size here.
  std::size_t add_floe(const FloeHydroGeometry& g);
  std::size_t size() const { return mass_.size(); }

  // Water-force wrench on every floe at time t, body frame, moment about the centre of mass.
  // State arrays as in the ice-field block: position (3N, global), orientation (4N, [w x y z],
  // body -> global), velocity (3N, body frame), angular velocity (3N, body frame).
  void compute(double t, std::span<const double> position, std::span<const double> orientation,
               std::span<const double> velocity, std::span<const double> angular_velocity,
               std::span<double> force_body, std::span<double> moment_body) const;

  // Restricts compute() to the listed floes (ascending ids; the ice field's active region): the
  // others' wrench entries are left as they were. The local-plane model then samples the waves
  // only at those floes; the panel model still computes every floe. Default: all floes.
  void set_active_floes(std::span<const std::uint32_t> ascending_ids);
  void set_all_floes_active();

  const FloeAddedMass& added_mass(std::size_t i) const { return added_mass_[i]; }
  double waterplane_area_m2(std::size_t i) const { return area_[i]; }
  double draught_m(std::size_t i) const { return draught_[i]; }  // free-floating
  const core::TriangleMesh& panel_mesh(std::size_t i) const { return meshes_[i]; }
  std::size_t panel_count() const { return tri_a_.size(); }  // 0 with local_plane
  const FloeHydroParams& params() const { return p_; }
  const core::WaterKinematics& water() const { return *water_; }

 private:
  void compute_panel(double t, std::span<const double> position,
                     std::span<const double> orientation, std::span<const double> velocity,
                     std::span<const double> angular_velocity, std::span<double> force_body,
                     std::span<double> moment_body) const;
  void compute_local_plane(double t, std::span<const double> position,
                           std::span<const double> orientation, std::span<const double> velocity,
                           std::span<const double> angular_velocity, std::span<double> force_body,
                           std::span<double> moment_body) const;
  // Surface patch kinematics at the points px_, py_, pz_ (SeaState's batch, or point queries of
  // any other WaterKinematics).
  void patch_kinematics(double t, std::size_t points) const;
  // Adds diffraction and Morison drag to the body-frame wrench of floe f; ub, ab: water velocity
  // and acceleration (global) at the floe's reference point.
  void add_diffraction_and_drag(std::size_t f, const core::Mat3& rt, const core::Vec3& ub,
                                const core::Vec3& ab, std::span<const double> velocity,
                                std::span<const double> angular_velocity, core::Vec3& fb,
                                core::Vec3& mb) const;

  const core::WaterKinematics* water_;
  const SeaState* sea_ = nullptr;  // the same water when it is a SeaState
  FloeHydroParams p_;
  double rho_ = 0.0, g_ = 0.0;

  // Per floe.
  std::vector<double> mass_, area_, draught_, radius_;
  std::vector<FloeAddedMass> added_mass_;
  std::vector<core::TriangleMesh> meshes_;  // refined, body frame
  std::vector<std::size_t> vertex_begin_, triangle_begin_, outline_begin_;
  // Body-frame panel vertices (all floes), triangles as global vertex indices, outlines.
  std::vector<double> bx_, by_, bz_;
  std::vector<std::uint32_t> tri_a_, tri_b_, tri_c_;
  std::vector<double> ox_, oy_;

  // Workspaces (sized in add_floe; compute() only writes into them).
  mutable std::vector<double> gx_, gy_, gz_, eta_;
  mutable std::vector<double> qx_, qy_, qz_, qwx_, qwy_, qwz_;
  mutable std::vector<std::size_t> qbegin_;  // per floe: first quadrature point (N + 1)
  mutable std::vector<double> ku_, kv_, kw_, kax_, kay_, kaz_, kp_;

  // local_plane: per floe the half thickness, the nominal centre of buoyancy height (body z) and
  // the outline's centroidal second moments per unit area (<x^2>, <xy>, <y^2>).
  std::vector<double> half_t_, cob_z_, rxx_, rxy_, ryy_;
  std::size_t max_outline_ = 0;
  mutable std::vector<double> px_, py_, pz_, peta_, pex_, pey_, pu_, pv_, pw_, pax_, pay_, paz_,
      pfx_, pfy_, pfz_, pjx_, pjy_;
  // Equivalent-disc waterplane averages per floe and wave component (floe-major).
  std::vector<double> area_w_, slope_w_;
  // Active floes (local plane): patch point k is floe active_[k]; the weights compacted likewise.
  bool all_active_ = true;
  std::vector<std::uint32_t> active_;
  std::vector<double> active_area_w_, active_slope_w_;
  mutable std::vector<double> clip_x_, clip_y_;
};

}  // namespace icesim::hydro
