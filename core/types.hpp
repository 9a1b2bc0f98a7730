#pragma once
// Basic value types shared by every module. Everything that crosses between ice/, vessel/ and
// gear/ (a pose, a velocity, a wrench) is one of these. SI units throughout; the global frame is
// right-handed with z up and the still-water surface at z = 0.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace icesim::core {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat =
    Eigen::Quaterniond;  // unit quaternion rotating body-frame vectors into the global frame
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

// Position of a body's reference point and its attitude, both in the global frame.
struct Pose {
  Vec3 position = Vec3::Zero();
  Quat orientation = Quat::Identity();

  Vec3 to_global(const Vec3& body_point) const { return position + orientation * body_point; }
  Vec3 to_body(const Vec3& global_point) const {
    return orientation.conjugate() * (global_point - position);
  }
};

// Velocity of a body's reference point and its angular velocity, both in the global frame.
struct Twist {
  Vec3 linear = Vec3::Zero();
  Vec3 angular = Vec3::Zero();

  // Velocity of a material point at global position p of a body whose reference point is at r.
  Vec3 velocity_at(const Vec3& reference, const Vec3& p) const {
    return linear + angular.cross(p - reference);
  }
};

// Force and moment in the global frame. The moment is about the reference point of the body the
// wrench acts on (the receiving block's pose.position), so wrenches from several sources add.
struct Wrench {
  Vec3 force = Vec3::Zero();
  Vec3 moment = Vec3::Zero();

  Wrench& operator+=(const Wrench& o) {
    force += o.force;
    moment += o.moment;
    return *this;
  }
  // Wrench of a force f applied at global point p, about the reference point r.
  static Wrench of_force_at(const Vec3& f, const Vec3& p, const Vec3& r) {
    return Wrench{f, (p - r).cross(f)};
  }
};

}  // namespace icesim::core
