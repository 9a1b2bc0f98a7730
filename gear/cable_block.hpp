#pragma once
// The lumped-mass cable block (Hall & Goupee 2015, "Validation of a lumped-mass mooring line
// model with DeepCwind semisubmersible model test data", Ocean Engineering 104): nodes joined by
// axial spring-damper segments that carry no compression, with buoyancy, Morison drag and added
// mass (normal and tangential) in the relative water velocity, flat-seabed contact, a winch at the
// top end that removes (hauls) or inserts (pays out) nodes, and the water-entry point.
//
// States (n nodes from the top, node 0, to the bottom, node n-1): top_segment_length (m,
//   unstretched, the winch's); node_state, interleaved per node [x y z vx vy vz] (m, m/s),
//   resizable, so that the implicit part's Jacobian is banded (half-bandwidth 12); hauled_mass
//   (kg). A prescribed node's (fixed or attached end) state follows the prescribed motion
//   through a relaxation (kTrackTime_s); the forces use the prescribed motion itself.
// IMEX split (Block::implicit_derivatives): the implicit part is dx/dt = v and the axial
//   tension (elastic + internal damping), bending, seabed contact and drag through the node mass
//   matrix, computed from the cable's own states only; weight, buoyancy, fluid inertia and the
//   settling damping stay explicit.
// Inputs (top end attached only): top_pose (pose), top_twist (twist) of the carrying body.
// Outputs: top_wrench (global frame; the force the line exerts on the top point, moment about
//   top_pose.position, i.e. the carrying body's reference point; zero moment for a fixed top),
//   top_tension (N, |top_wrench.force|), node_count, unstretched_length (m), water_entry
//   (vector3, global), total_mass (kg, nodes still out of the winch), hauled_mass (kg),
//   seabed_normal_force (N), mechanical_energy (J: kinetic + gravity + strain + bending; no
//   buoyancy).
// Bending (sections' bending_stiffness > 0; gear/cable_bending.hpp) is in derivatives() and in
//   the implicit part: explicit bending under the IMEX split (dx/dt = v implicit) grows the
//   highest bending modes even well inside 2 / omega_max (docs/gear.md). It couples nodes
//   i-2..i+2, beyond the stage solver's block-tridiagonal Jacobian. Soft bending (its omega_max
//   at most 2 / the explicit part's step limit) keeps the stage solver, with bending left out
//   of its Jacobian (a modified Newton iteration, contraction ~ (gamma omega_max)^2 <= 0.8);
//   stiffer bending uses the framework's difference-quotient band solver (half-bandwidth 18).
#include <limits>
#include <memory>
#include <vector>

#include "core/block.hpp"
#include "core/water_kinematics.hpp"
#include "gear/block_tridiagonal.hpp"
#include "gear/cable_params.hpp"
#include "gear/cable_stable_step.hpp"

namespace icesim::gear {

class CableBlock final : public core::Block {
 public:
  // `water` may be null: then the cable is in vacuum with gravity params.gravity_m_s2.
  CableBlock(std::string name, CableParams p, std::shared_ptr<const core::WaterKinematics> water);

  void initial_state(core::StateView x) const override;
  void outputs(const core::StepContext& c, core::ConstStateView x,
               core::OutputView y) const override;
  void derivatives(const core::StepContext& c, core::ConstStateView x,
                   core::StateView dx) const override;
  core::EventResult after_step(const core::StepContext& c, core::StateBuffer& x) override;
  bool has_events() const override { return p_.winch.enabled; }
  double stable_step_limit() const override { return stable_.limit_s; }
  std::string stable_step_reason() const override { return stable_.reason; }
  bool has_implicit_part() const override { return true; }
  void implicit_derivatives(double t, core::ConstStateView x, core::StateView dx) const override;
  std::size_t implicit_bandwidth() const override {
    return provides_implicit_solver() ? kStride + 6 : 3 * kStride;  // bending: nodes i-2..i+2
  }
  // The stage systems (I - gamma J) z = b of the implicit part, solved by eliminating the
  // velocities: a block-tridiagonal system in the node positions (gear/cable_implicit_solver.cpp).
  bool provides_implicit_solver() const override { return !bending_ || soft_bending_; }
  bool implicit_setup(double t, core::ConstStateView x, double gamma) override;
  void implicit_solve(core::StateView b_in_z_out) const override;
  // The Jacobian the stage solver uses, dense over the block's states (row-major), for tests:
  // exact for the axial tension and the seabed; the drag's and the mass matrix's dependence on
  // the node tangent and submerged share, the (soft) bending, and the top length's column, are
  // left out.
  std::vector<double> implicit_jacobian(double t, core::ConstStateView x) const;
  double explicit_part_step_limit() const override { return explicit_.limit_s; }
  std::string explicit_part_step_reason() const override { return explicit_.reason; }

  // Layout of the block's state: top length, then kStride values per node, then hauled mass.
  static constexpr std::size_t kStride = 6;
  static constexpr double kTrackTime_s = 0.1;  // relaxation of a prescribed node's state
  // Strain over which the internal damping grows from zero (cable_block.cpp, damping_ramp).
  static constexpr double kDampingRampStrain = 1e-5;
  static std::size_t position_index(std::size_t node, int axis) {
    return 1 + kStride * node + static_cast<std::size_t>(axis);
  }
  static std::size_t velocity_index(std::size_t node, int axis) {
    return position_index(node, axis) + 3;
  }

  const CableParams& params() const { return p_; }
  std::size_t node_count() const { return seg_l0_.size() + 1; }
  double gravity() const { return g_; }
  double water_density() const { return rho_; }
  core::StateId node_state() const { return nodes_; }
  // Where the gear crosses z = 0 from the top node down, interpolated along the line (see
  // docs/gear.md); the bottom node when it never does, the top node when it starts submerged.
  static core::Vec3 water_entry_point(std::span<const double> x, std::span<const double> y,
                                      std::span<const double> z);
  // Where the straight line from `top` along the unit direction `q` (the top segment's tension
  // direction, from the top node to the next) reaches z = 0; `fallback` when it never does (top
  // under water, or the line not going down).
  static core::Vec3 water_entry_from_direction(const core::Vec3& top, const core::Vec3& q,
                                               const core::Vec3& fallback);

 private:
  struct Segments {  // per segment, top to bottom
    std::vector<double> ea, c_int, mu, area, cdn, cdt, can, cat, nominal, ei;
  };
  struct NodeProps {  // tributary halves of the adjacent segments (unstretched)
    double m, vol, cdn, cdt, can, cat, dl, d;
  };
  NodeProps node_props(std::size_t i, double top_len) const;
  // node_props from props_ (nodes 2 on, which do not depend on the top length) or computed.
  NodeProps cached_props(std::size_t i, double top_len) const {
    return i < 2 ? node_props(i, top_len) : props_[i];
  }
  double submerged_share(double depth, double diameter) const;
  void compute(const core::StepContext& c, core::ConstStateView x) const;
  void resize_workspace();
  void load_implicit_nodes(double t, core::ConstStateView x) const;       // wi_ from the state
  void implicit_jacobian_blocks(double t, core::ConstStateView x) const;  // fills wj_ A, B
  double winch_rate(double t, double top_len) const;  // d(top unstretched length)/dt
  core::Vec3 top_point(const core::StepContext& c, core::Twist* twist, core::Pose* pose) const;

  CableParams p_;
  std::shared_ptr<const core::WaterKinematics> water_;
  double g_ = 9.80665, rho_ = 0.0, bed_z_ = 0.0;
  bool bed_ = false;
  std::vector<double> seg_l0_;  // unstretched lengths; [0] is shadowed by the state when winching
  Segments seg_;
  std::vector<double> pm_mass_, pm_volume_, pm_cda_, pm_ca_;  // per node point masses
  StableStep stable_, explicit_;
  std::vector<NodeProps> props_;  // per node, set by resize_workspace
  std::vector<double> inv_l0_;    // 1 / unstretched length per segment ([0]: use the state's)
  std::vector<double> wet_inv_alpha_, wet_kappa_;  // mass-matrix inverse, fully submerged
  double initial_mass_ = 0.0;
  bool bending_ = false;       // some section has EI > 0
  bool soft_bending_ = false;  // bending_ and omega_max <= 2 / explicit_.limit_s (see above)
  // Per node bending spring EI / lbar (bending_ only); [1] depends on the top length and is set
  // by each evaluation before use (compute() and implicit_derivatives()).
  mutable std::vector<double> bend_k_;

  core::StateId top_len_, nodes_, hauled_;
  core::InputId pose_in_, twist_in_;
  core::OutputId wrench_out_, tension_out_, count_out_, length_out_, entry_out_, mass_out_,
      hauled_out_, bed_out_, energy_out_;

  // Workspace, sized in the constructor and after_step only (no allocation per evaluation).
  struct Work {
    std::vector<double> x, y, z, vx, vy, vz;           // node kinematics with prescribed ends
    std::vector<double> u, v, w, ax, ay, az, pd, eta;  // water at the nodes
    std::vector<double> fx, fy, fz, mass, adn, adt;    // node loads, mass, added-mass terms
    std::vector<double> qx, qy, qz, tension;           // segment unit vectors, tension
    double t = 0.0;
    const double* key = nullptr;
    double top_fx = 0, top_fy = 0, top_fz = 0, bed_force = 0, energy = 0, mass_total = 0;
  };
  mutable Work w_;
  // The implicit part's workspace (separate, so it never invalidates w_).
  struct ImplicitWork {
    std::vector<double> x, y, z, vx, vy, vz, eta, u, v, w, ax, ay, az, pd, fx, fy, fz, qx, qy, qz;
    double eta_t = std::numeric_limits<double>::quiet_NaN();
  };
  mutable ImplicitWork wi_;
  // The stage solver's workspace: per node the 3x3 blocks of d(acceleration)/d(positions) (a*)
  // and d(acceleration)/d(velocities) (b*) to the previous, own and next node, the reduced
  // position system, and the solve's vectors. Sized with the node count (resize_workspace).
  struct JacobianWork {
    std::vector<core::Mat3> al, ad, au, bl, bd, bu;
    std::vector<char> prescribed;
    std::vector<core::Vec3> c, r;
    BlockTridiagonal3 s;
    double gamma = 0.0;
  };
  mutable JacobianWork wj_;
};

}  // namespace icesim::gear
