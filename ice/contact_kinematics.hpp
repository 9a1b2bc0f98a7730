#pragma once
// Glue between the common plane, the rigid-body states and a contact law: the kinematics a law
// needs at the contact point, and the wrenches its force puts on the two bodies.
#include "core/types.hpp"
#include "ice/common_plane.hpp"
#include "ice/contact_law.hpp"

namespace icesim::ice {

struct BodyState {
  const core::Pose* pose = nullptr;    // reference point and attitude
  const core::Twist* twist = nullptr;  // velocity of the reference point, angular velocity
  double mass_kg = 0.0;                // +infinity for a body that is not moved by contacts (hull)
  double radius_m = 0.0;               // curvature radius for Hertz; bounding radius of a floe
};

// Relative velocity v_B - v_A of the material points at the contact point, relative angular
// velocity w_A - w_B, effective mass m_A m_B / (m_A + m_B) (m_A if B is infinitely heavy) and
// effective radius R_A R_B / (R_A + R_B).
ContactKinematics contact_kinematics(const CommonPlaneResult& cp, const BodyState& a,
                                     const BodyState& b, double dt_s);

// The law's force and torque as wrenches about each body's reference point (B gets the opposite).
void contact_wrenches(const ContactForce& f, const core::Vec3& point, const core::Pose& pose_a,
                      const core::Pose& pose_b, core::Wrench& on_a, core::Wrench& on_b);

}  // namespace icesim::ice
