#include "ice/contact_kinematics.hpp"

#include <cmath>

namespace icesim::ice {

ContactKinematics contact_kinematics(const CommonPlaneResult& cp, const BodyState& a,
                                     const BodyState& b, double dt_s) {
  ContactKinematics k;
  k.depth_m = cp.depth_m;
  k.area_m2 = cp.area_m2;
  k.normal = cp.normal;
  const core::Vec3 va = a.twist->velocity_at(a.pose->position, cp.point);
  const core::Vec3 vb = b.twist->velocity_at(b.pose->position, cp.point);
  k.relative_velocity_m_s = vb - va;
  k.relative_angular_velocity_rad_s = a.twist->angular - b.twist->angular;
  // Reduced mass and radius; an immovable partner (infinite mass or flat: infinite radius)
  // leaves the finite one.
  k.effective_mass_kg = std::isinf(b.mass_kg)   ? a.mass_kg
                        : std::isinf(a.mass_kg) ? b.mass_kg
                                                : a.mass_kg * b.mass_kg / (a.mass_kg + b.mass_kg);
  k.effective_radius_m = std::isinf(b.radius_m) ? a.radius_m
                         : std::isinf(a.radius_m)
                             ? b.radius_m
                             : a.radius_m * b.radius_m / (a.radius_m + b.radius_m);
  k.dt_s = dt_s;
  return k;
}

void contact_wrenches(const ContactForce& f, const core::Vec3& point, const core::Pose& pose_a,
                      const core::Pose& pose_b, core::Wrench& on_a, core::Wrench& on_b) {
  on_a = core::Wrench::of_force_at(f.force_on_a_n, point, pose_a.position);
  on_a.moment += f.torque_on_a_nm;
  on_b = core::Wrench::of_force_at(-f.force_on_a_n, point, pose_b.position);
  on_b.moment -= f.torque_on_a_nm;
}

}  // namespace icesim::ice
