#include "core/prescribed_motion_block.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace icesim::core {

void PrescribedMotionBlock::Params::validate() const {
  if (!position_m.allFinite()) throw InputError("position: expected finite numbers");
  if (!velocity_m_s.allFinite()) throw InputError("velocity: expected finite numbers");
  if (!std::isfinite(yaw_rate_rad_s)) throw InputError("yaw_rate: expected a finite number");
  if (!(std::abs(orientation.norm() - 1.0) < 1e-9))
    throw InputError("orientation: expected a unit quaternion");
}

PrescribedMotionBlock::Params PrescribedMotionBlock::Params::read(const ParamReader& r) {
  Params p;
  p.position_m = r.vec3("position", Vec3::Zero());
  const Vec3 rpy = r.vec3("orientation", Vec3::Zero()) * (M_PI / 180.0);  // roll pitch yaw, deg
  p.orientation = Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) *
                  Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
                  Eigen::AngleAxisd(rpy.x(), Vec3::UnitX());
  p.velocity_m_s = r.vec3("velocity", Vec3::Zero());
  p.yaw_rate_rad_s = r.number("yaw_rate", 0.0) * (M_PI / 180.0);  // deg/s in files
  if (!p.velocity_m_s.allFinite()) r.fail("velocity", "finite numbers in m/s");
  if (!std::isfinite(p.yaw_rate_rad_s)) r.fail("yaw_rate", "a finite number in deg/s");
  p.validate();
  return p;
}

PrescribedMotionBlock::PrescribedMotionBlock(std::string name, Params p)
    : Block(std::move(name)), p_(p) {
  p_.orientation.normalize();
  p_.validate();
  pose_out_ = declare_output("pose", PortType::kPose);
  twist_out_ = declare_output("twist", PortType::kTwist);
}

Pose PrescribedMotionBlock::pose_at(double t_s) const {
  // Yaw about global z, applied after the initial attitude: q(t) = Rz(r t) q0.
  const Quat yaw(Eigen::AngleAxisd(p_.yaw_rate_rad_s * t_s, Vec3::UnitZ()));
  return Pose{p_.position_m + p_.velocity_m_s * t_s, (yaw * p_.orientation).normalized()};
}

Twist PrescribedMotionBlock::twist() const {
  return Twist{p_.velocity_m_s, Vec3(0.0, 0.0, p_.yaw_rate_rad_s)};
}

void PrescribedMotionBlock::outputs(const StepContext& c, ConstStateView, OutputView y) const {
  y.set(pose_out_, pose_at(c.time()));
  y.set(twist_out_, twist());
}

}  // namespace icesim::core
