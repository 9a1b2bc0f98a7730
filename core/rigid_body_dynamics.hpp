#pragma once
// 6-DOF Newton-Euler equations of a rigid body in its body frame, shared by the rigid-body block,
// the ice floes (structure-of-arrays) and the hull. State per body:
//   p  position of the centre of mass, global frame            (3)
//   q  unit quaternion, body -> global                          (4, [w x y z])
//   v  velocity of the centre of mass, body frame               (3)
//   w  angular velocity, body frame                             (3)
// Equations (e.g. Fossen 2011, "Handbook of Marine Craft Hydrodynamics", eqs. 3.36 and 2.88):
//   dp/dt = R(q) v
//   dq/dt = 1/2 q (x) [0, w]  - k_b (|q|^2 - 1) q      (Baumgarte term keeps |q| at 1)
//   m (dv/dt + w x v) = F_b
//   I dw/dt + w x (I w) = M_b
#include "core/types.hpp"

namespace icesim::core {

// Rate at which the quaternion norm is pulled back to 1 [1/s]. Small against any body motion, so
// it does not change the dynamics, large enough that drift cannot accumulate over long runs.
inline constexpr double kQuaternionStabilisation = 1.0;

struct RigidBodyRates {
  Vec3 dp;
  Eigen::Vector4d dq;  // [w x y z]
  Vec3 dv;
  Vec3 dw;
};

// Rates for one body. q is [w x y z] (not necessarily exactly unit). F_b, M_b are in the body
// frame, M_b about the centre of mass.
inline RigidBodyRates rigid_body_rates(double mass, const Mat3& inertia, const Mat3& inv_inertia,
                                       const Eigen::Vector4d& q, const Vec3& v, const Vec3& w,
                                       const Vec3& force_body, const Vec3& moment_body) {
  const double n2 = q.squaredNorm();
  const Quat qn = Quat(q[0], q[1], q[2], q[3]).normalized();
  RigidBodyRates r;
  r.dp = qn * v;
  // q (x) [0, w]: quaternion product with a pure quaternion.
  const double qw = q[0], qx = q[1], qy = q[2], qz = q[3];
  r.dq[0] = 0.5 * (-qx * w.x() - qy * w.y() - qz * w.z());
  r.dq[1] = 0.5 * (qw * w.x() + qy * w.z() - qz * w.y());
  r.dq[2] = 0.5 * (qw * w.y() + qz * w.x() - qx * w.z());
  r.dq[3] = 0.5 * (qw * w.z() + qx * w.y() - qy * w.x());
  r.dq -= kQuaternionStabilisation * (n2 - 1.0) * q;
  r.dv = force_body / mass - w.cross(v);
  r.dw = inv_inertia * (moment_body - w.cross(inertia * w));
  return r;
}

}  // namespace icesim::core
