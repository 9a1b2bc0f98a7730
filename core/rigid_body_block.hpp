#pragma once
// A free 6-DOF rigid body: the block that floes and hulls reuse through rigid_body_dynamics.hpp.
// Inputs:  external_wrench (wrench, optional; global frame, moment about the centre of mass)
// Outputs: pose, twist (global frame), kinetic_energy, angular_momentum (global, about the CoM),
//          euler_angles (roll, pitch, yaw, rad; z-y-x convention)
#include "core/block.hpp"
#include "core/param_reader.hpp"

namespace icesim::core {

class RigidBodyBlock final : public Block {
 public:
  struct Params {
    double mass_kg = 1.0;
    Mat3 inertia_kg_m2 = Mat3::Identity();  // about the centre of mass, body axes
    Vec3 position_m = Vec3::Zero();
    Quat orientation = Quat::Identity();
    Vec3 velocity_m_s = Vec3::Zero();            // global frame
    Vec3 angular_velocity_rad_s = Vec3::Zero();  // body frame
    Vec3 constant_force_n = Vec3::Zero();        // global frame
    Vec3 constant_moment_n_m = Vec3::Zero();     // body frame
    double gravity_m_s2 = 0.0;                   // weight -m g along global z when > 0

    void validate() const;  // throws InputError naming the key
    static Params read(const ParamReader& r);
  };

  RigidBodyBlock(std::string name, Params p);

  void initial_state(StateView x) const override;
  void outputs(const StepContext& c, ConstStateView x, OutputView y) const override;
  void derivatives(const StepContext& c, ConstStateView x, StateView dx) const override;
  EventResult after_step(const StepContext& c, StateBuffer& x) override;
  bool has_events() const override { return true; }

  const Params& params() const { return p_; }

 private:
  Params p_;
  Mat3 inv_inertia_;
  StateId position_, orientation_, velocity_, angular_velocity_;
  InputId wrench_in_;
  OutputId pose_out_, twist_out_, energy_out_, momentum_out_, euler_out_;
};

}  // namespace icesim::core
