#pragma once
// A body moving kinematically: constant global velocity from an initial pose, optionally with a
// constant yaw rate about the global vertical through the body origin. No states; the pose and
// twist are closed-form functions of time, so a hull driven by it moves exactly as prescribed
// whatever loads act on it (towing-carriage or "rigid hull pushed at constant speed" cases).
// Outputs: pose, twist (global frame; the twist's linear part is the velocity of the body origin).
#include "core/block.hpp"
#include "core/param_reader.hpp"

namespace icesim::core {

class PrescribedMotionBlock final : public Block {
 public:
  struct Params {
    Vec3 position_m = Vec3::Zero();       // body origin at t = 0, global frame
    Quat orientation = Quat::Identity();  // attitude at t = 0, body -> global
    Vec3 velocity_m_s = Vec3::Zero();     // constant, global frame
    double yaw_rate_rad_s = 0.0;          // constant, about global z

    void validate() const;  // throws InputError naming the key
    static Params read(const ParamReader& r);
  };

  PrescribedMotionBlock(std::string name, Params p);

  void initial_state(StateView) const override {}  // no states
  void outputs(const StepContext& c, ConstStateView x, OutputView y) const override;
  void derivatives(const StepContext&, ConstStateView, StateView) const override {}
  // Pose and twist at time t (also used by outputs()).
  Pose pose_at(double t_s) const;
  Twist twist() const;
  const Params& params() const { return p_; }

 private:
  Params p_;
  OutputId pose_out_, twist_out_;
};

}  // namespace icesim::core
