#pragma once
// The lumped-mass cable block (Hall & Goupee 2015, "Validation of a lumped-mass mooring line
// model with DeepCwind semisubmersible model test data", Ocean Engineering 104): nodes joined by
// axial spring-damper segments that carry no compression, with buoyancy, Morison drag and added
// mass (normal and tangential) in the relative water velocity, flat-seabed contact, a winch at the
// top end that removes (hauls) or inserts (pays out) nodes, and the water-entry point.
//
// States (structure of arrays; n nodes from the top, node 0, to the bottom, node n-1):
//   node_position [x0..xn-1, y0..yn-1, z0..zn-1] (m), node_velocity likewise (m/s): resizable;
//   top_segment_length (m, unstretched, the winch's), hauled_mass (kg).
// Inputs (top end attached only): top_pose (pose), top_twist (twist) of the carrying body.
// Outputs: top_wrench (global frame; the force the line exerts on the top point, moment about
//   top_pose.position, i.e. the carrying body's reference point; zero moment for a fixed top),
//   top_tension (N, |top_wrench.force|), node_count, unstretched_length (m), water_entry
//   (vector3, global), total_mass (kg, nodes still out of the winch), hauled_mass (kg),
//   seabed_normal_force (N), mechanical_energy (J: kinetic + gravity + strain; no buoyancy).
#include <memory>
#include <vector>

#include "core/block.hpp"
#include "core/water_kinematics.hpp"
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

  const CableParams& params() const { return p_; }
  std::size_t node_count() const { return seg_l0_.size() + 1; }
  double gravity() const { return g_; }
  double water_density() const { return rho_; }
  core::StateId position_state() const { return pos_; }
  core::StateId velocity_state() const { return vel_; }
  // Where the gear crosses z = 0 from the top node down, interpolated along the line (see
  // docs/gear.md); the bottom node when it never does, the top node when it starts submerged.
  static core::Vec3 water_entry_point(std::span<const double> x, std::span<const double> y,
                                      std::span<const double> z);

 private:
  struct Segments {  // per segment, top to bottom
    std::vector<double> ea, c_int, mu, area, cdn, cdt, can, cat, nominal;
  };
  void compute(const core::StepContext& c, core::ConstStateView x) const;
  void resize_workspace();
  double winch_rate(double t, double top_len) const;  // d(top unstretched length)/dt
  core::Vec3 top_point(const core::StepContext& c, core::Twist* twist, core::Pose* pose) const;

  CableParams p_;
  std::shared_ptr<const core::WaterKinematics> water_;
  double g_ = 9.80665, rho_ = 0.0, bed_z_ = 0.0;
  bool bed_ = false;
  std::vector<double> seg_l0_;  // unstretched lengths; [0] is shadowed by the state when winching
  Segments seg_;
  std::vector<double> pm_mass_, pm_volume_, pm_cda_, pm_ca_;  // per node point masses
  StableStep stable_;
  double initial_mass_ = 0.0;

  core::StateId pos_, vel_, top_len_, hauled_;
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
};

}  // namespace icesim::gear
