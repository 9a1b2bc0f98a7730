#include "core/rigid_body_block.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/errors.hpp"
#include "core/rigid_body_dynamics.hpp"

namespace icesim::core {

namespace {
Eigen::Vector4d as_vec4(std::span<const double> s) { return {s[0], s[1], s[2], s[3]}; }
Vec3 as_vec3(std::span<const double> s) { return {s[0], s[1], s[2]}; }
}  // namespace

void RigidBodyBlock::Params::validate() const {
  if (!(mass_kg > 0)) throw InputError("mass: expected a positive number");
  Eigen::SelfAdjointEigenSolver<Mat3> es(inertia_kg_m2);
  if (!inertia_kg_m2.isApprox(inertia_kg_m2.transpose(), 1e-12) || es.eigenvalues().minCoeff() <= 0)
    throw InputError("inertia: expected a symmetric positive-definite tensor");
  const Eigen::Vector3d l = es.eigenvalues();
  // Triangle inequality of principal moments: any real mass distribution satisfies it.
  if (l[0] + l[1] < l[2] * (1 - 1e-12))
    throw InputError("inertia: principal moments violate the triangle inequality");
}

RigidBodyBlock::Params RigidBodyBlock::Params::read(const ParamReader& r) {
  Params p;
  p.mass_kg = r.positive("mass");
  if (r.has("inertia")) {
    const std::vector<double> v = r.numbers("inertia");
    if (v.size() == 3) {
      p.inertia_kg_m2 = Vec3(v[0], v[1], v[2]).asDiagonal();
    } else if (v.size() == 6) {
      // [Ixx, Iyy, Izz, Ixy, Ixz, Iyz]
      p.inertia_kg_m2 << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
    } else {
      r.fail("inertia", "[Ixx, Iyy, Izz] or [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] in kg m2");
    }
  } else {
    r.fail("inertia", "[Ixx, Iyy, Izz] or [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] in kg m2");
  }
  Eigen::SelfAdjointEigenSolver<Mat3> es(p.inertia_kg_m2);
  if (!(es.eigenvalues().minCoeff() > 0))
    r.fail("inertia", "a positive-definite inertia tensor in kg m2");
  const Eigen::Vector3d l = es.eigenvalues();
  if (l[0] + l[1] < l[2] * (1 - 1e-12))
    r.fail("inertia", "principal moments that satisfy the triangle inequality");
  p.position_m = r.vec3("position", Vec3::Zero());
  const Vec3 rpy = r.vec3("orientation", Vec3::Zero()) * (M_PI / 180.0);  // roll pitch yaw, deg
  p.orientation = Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) *
                  Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
                  Eigen::AngleAxisd(rpy.x(), Vec3::UnitX());
  p.velocity_m_s = r.vec3("velocity", Vec3::Zero());
  p.angular_velocity_rad_s = r.vec3("angular_velocity", Vec3::Zero()) * (M_PI / 180.0);
  p.constant_force_n = r.vec3("force", Vec3::Zero());
  p.constant_moment_n_m = r.vec3("moment", Vec3::Zero());
  p.gravity_m_s2 = r.boolean("gravity", false) ? 9.80665 : 0.0;
  return p;
}

RigidBodyBlock::RigidBodyBlock(std::string name, Params p) : Block(std::move(name)), p_(p) {
  p_.validate();
  inv_inertia_ = p_.inertia_kg_m2.inverse();
  position_ = declare_state("position", 3, "m");
  orientation_ = declare_state("orientation", 4, "1");
  velocity_ = declare_state("velocity_body", 3, "m/s");
  angular_velocity_ = declare_state("angular_velocity_body", 3, "rad/s");
  wrench_in_ = declare_input("external_wrench", PortType::kWrench, "", /*required=*/false);
  pose_out_ = declare_output("pose", PortType::kPose);
  twist_out_ = declare_output("twist", PortType::kTwist);
  energy_out_ = declare_output("kinetic_energy", PortType::kScalar, "J");
  momentum_out_ = declare_output("angular_momentum", PortType::kVector3, "kg m2/s");
  euler_out_ = declare_output("euler_angles", PortType::kVector3, "rad");
}

void RigidBodyBlock::initial_state(StateView x) const {
  encode(p_.position_m, x[position_]);
  const Quat q = p_.orientation.normalized();
  auto o = x[orientation_];
  o[0] = q.w();
  o[1] = q.x();
  o[2] = q.y();
  o[3] = q.z();
  encode(Vec3(q.conjugate() * p_.velocity_m_s), x[velocity_]);
  encode(p_.angular_velocity_rad_s, x[angular_velocity_]);
}

void RigidBodyBlock::outputs(const StepContext&, ConstStateView x, OutputView y) const {
  const Eigen::Vector4d qv = as_vec4(x[orientation_]);
  const Quat q = Quat(qv[0], qv[1], qv[2], qv[3]).normalized();
  const Vec3 v = as_vec3(x[velocity_]);
  const Vec3 w = as_vec3(x[angular_velocity_]);
  y.set(pose_out_, Pose{as_vec3(x[position_]), q});
  y.set(twist_out_, Twist{q * v, q * w});
  y.set(energy_out_, 0.5 * p_.mass_kg * v.squaredNorm() + 0.5 * w.dot(p_.inertia_kg_m2 * w));
  y.set(momentum_out_, Vec3(q * (p_.inertia_kg_m2 * w)));
  const Vec3 ypr = q.toRotationMatrix().eulerAngles(2, 1, 0);
  y.set(euler_out_, Vec3(ypr[2], ypr[1], ypr[0]));
}

void RigidBodyBlock::derivatives(const StepContext& c, ConstStateView x, StateView dx) const {
  const Eigen::Vector4d qv = as_vec4(x[orientation_]);
  const Quat q = Quat(qv[0], qv[1], qv[2], qv[3]).normalized();
  const Wrench ext = c.input_wrench(wrench_in_);
  Vec3 f_global = ext.force + p_.constant_force_n;
  f_global.z() -= p_.mass_kg * p_.gravity_m_s2;
  const Vec3 f_body = q.conjugate() * f_global;
  const Vec3 m_body = q.conjugate() * ext.moment + p_.constant_moment_n_m;
  const RigidBodyRates r =
      rigid_body_rates(p_.mass_kg, p_.inertia_kg_m2, inv_inertia_, qv, as_vec3(x[velocity_]),
                       as_vec3(x[angular_velocity_]), f_body, m_body);
  encode(r.dp, dx[position_]);
  auto dq = dx[orientation_];
  for (int i = 0; i < 4; ++i) dq[i] = r.dq[i];
  encode(r.dv, dx[velocity_]);
  encode(r.dw, dx[angular_velocity_]);
}

EventResult RigidBodyBlock::after_step(const StepContext&, StateBuffer& x) {
  // The rates use q / |q|, so the norm has no effect on the motion; renormalising only keeps the
  // numbers tidy. It restarts the integrator, so it happens only past 1e-6 (the Baumgarte term in
  // rigid_body_rates keeps the drift far below that for adaptive runs).
  std::vector<double>& q = x[orientation_];
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (std::abs(n - 1.0) < 1e-6) return {};
  for (double& v : q) v /= n;
  EventResult r;
  r.state_changed = true;
  return r;
}

}  // namespace icesim::core
