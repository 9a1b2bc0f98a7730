#include "vessel/cummins_vessel_block.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "core/errors.hpp"
#include "hydro/radiation_fit.hpp"
#include "hydro/sea_state.hpp"

namespace icesim::vessel {

namespace {
core::Mat3 skew(const core::Vec3& v) {
  core::Mat3 s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}
core::Quat attitude_quat(double phi, double theta, double psi) {
  // z-y-x Euler angles (Fossen 2011 eq. 2.18)
  return core::Quat(Eigen::AngleAxisd(psi, core::Vec3::UnitZ()) *
                    Eigen::AngleAxisd(theta, core::Vec3::UnitY()) *
                    Eigen::AngleAxisd(phi, core::Vec3::UnitX()));
}
core::Vec3 v3(std::span<const double> s) { return {s[0], s[1], s[2]}; }
}  // namespace

core::Mat6 rigid_body_mass_matrix(double m, const core::Mat3& ig, const core::Vec3& rg) {
  core::Mat6 M = core::Mat6::Zero();
  const core::Mat3 s = skew(rg);
  // Fossen 2011 eq. 3.44 (parallel-axis theorem for I_o = I_g - m S^2(r_g))
  M.block<3, 3>(0, 0) = m * core::Mat3::Identity();
  M.block<3, 3>(0, 3) = -m * s;
  M.block<3, 3>(3, 0) = m * s;
  M.block<3, 3>(3, 3) = ig - m * s * s;
  return M;
}

CumminsVesselBlock::CumminsVesselBlock(std::string name, VesselParams p,
                                       std::shared_ptr<const core::WaterKinematics> sea)
    : Block(std::move(name)), p_(std::move(p)), sea_(std::move(sea)) {
  p_.validate();
  db_ = p_.database;
  db_->validate(p_.database_file.empty() ? "vessel.database" : p_.database_file);
  if (!db_->radiation_models.empty()) {
    models_ = db_->radiation_models;
    if (!db_->has_added_mass_inf)
      throw core::InputError("vessel.database: has radiation models but no A(inf)");
  } else if (db_->num_frequencies() > 0) {
    // No identified models on file: fit them now (Perez & Fossen 2008 via hydro::radiation_fit).
    auto copy = std::make_shared<hydro::HydroDatabase>(*db_);
    hydro::RadiationFitOptions o;
    o.max_order = p_.radiation_max_order;
    o.tolerance = p_.radiation_tolerance;
    models_ = hydro::fit_radiation_models(*copy, o);
    db_ = copy;
  }
  radiation_ = hydro::RadiationStateSpace(models_);

  m_rb_ = rigid_body_mass_matrix(p_.mass_kg, p_.inertia_kg_m2, p_.cog_m);
  mass_ = m_rb_ + (db_->has_added_mass_inf ? db_->added_mass_inf : core::Mat6::Zero());
  Eigen::LDLT<core::Mat6> ldlt(mass_);
  if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 0))
    throw core::InputError(
        "vessel: M_RB + A_inf is not positive definite (check mass, inertia, "
        "database)");
  mass_inv_ = mass_.inverse();
  // Towing mode: the 5 free DOFs (all but surge) with surge acceleration prescribed.
  {
    const int idx[5] = {1, 2, 3, 4, 5};
    Eigen::Matrix<double, 5, 5> m5;
    for (int a = 0; a < 5; ++a)
      for (int b = 0; b < 5; ++b) m5(a, b) = mass_(idx[a], idx[b]);
    towed_inv_ = m5.inverse();
  }
  stiffness_ = db_->has_hydrostatic_stiffness ? db_->hydrostatic_stiffness : core::Mat6::Zero();
  for (int i = 0; i < 6; ++i) {
    stiffness_(i, 0) = stiffness_(i, 1) = stiffness_(i, 5) = 0.0;  // no surge/sway/yaw restoring
  }

  if (auto* s = dynamic_cast<const hydro::SeaState*>(sea_.get()))
    waves_ = WaveExcitation(*db_, s->components());
  resistance_ = CalmWaterResistance(p_.resistance);
  if (!p_.hull_mesh_file.empty())
    hull_ = HullGeometry::from_file(p_.hull_mesh_file, p_.waterline_z_m);

  position_ = declare_state("position", 3, "m");
  attitude_ = declare_state("attitude", 3, "rad");
  velocity_ = declare_state("velocity", 6, "m/s, rad/s");
  has_radiation_state_ = radiation_.state_size() > 0;
  if (has_radiation_state_)
    radiation_state_ = declare_state("radiation", radiation_.state_size(), "m or rad");
  speed_i_ = declare_state("speed_integral", 1, "m");
  heading_i_ = declare_state("heading_integral", 1, "rad s");
  segment_ = declare_state("waypoint_segment", 1, "1");

  wrench_in_ = declare_input("external_wrench", core::PortType::kWrench, "", false);
  pose_out_ = declare_output("pose", core::PortType::kPose);
  twist_out_ = declare_output("twist", core::PortType::kTwist);
  cog_out_ = declare_output("cog_position", core::PortType::kVector3, "m");
  speed_out_ = declare_output("speed", core::PortType::kScalar, "m/s");
  heading_out_ = declare_output("heading", core::PortType::kScalar, "rad");
  euler_out_ = declare_output("euler_angles", core::PortType::kVector3, "rad");
  thrust_out_ = declare_output("thrust", core::PortType::kScalar, "N");
  yaw_out_ = declare_output("yaw_moment", core::PortType::kScalar, "N m");
  // tow_force depends on the external wrench at the same instant only in towing mode; declaring
  // it feedthrough otherwise would make a loop of every ice or gear load fed back to the hull.
  tow_out_ = declare_output("tow_force", core::PortType::kScalar, "N",
                            /*feedthrough=*/p_.towing.enabled);
  eta_out_ = declare_output("wave_elevation", core::PortType::kScalar, "m");
  xte_out_ = declare_output("cross_track_error", core::PortType::kScalar, "m");
  tip_pose_out_ = declare_output("crane_tip_pose", core::PortType::kPose);
  tip_twist_out_ = declare_output("crane_tip_twist", core::PortType::kTwist);
}

double CumminsVesselBlock::tow_speed(double t) const {
  const TowingParams& tw = p_.towing;
  if (tw.ramp_time_s <= 0 || t >= tw.ramp_time_s) return tw.speed_m_s;
  return tw.speed_m_s * std::max(0.0, t) / tw.ramp_time_s;
}
double CumminsVesselBlock::tow_acceleration(double t) const {
  const TowingParams& tw = p_.towing;
  if (tw.ramp_time_s <= 0 || t >= tw.ramp_time_s || t < 0) return 0.0;
  return tw.speed_m_s / tw.ramp_time_s;
}

void CumminsVesselBlock::initial_state(core::StateView x) const {
  core::encode(p_.position_m, x[position_]);
  core::encode(p_.attitude_rad, x[attitude_]);
  auto v = x[velocity_];
  for (int i = 0; i < 6; ++i) v[static_cast<std::size_t>(i)] = p_.velocity[i];
  if (p_.towing.enabled) v[0] = tow_speed(0.0);
  if (has_radiation_state_)
    for (double& z : x[radiation_state_]) z = 0.0;
  x[speed_i_][0] = 0.0;
  x[heading_i_][0] = 0.0;
  x[segment_][0] = p_.waypoints.enabled()
                       ? static_cast<double>(
                             advance_segment(p_.waypoints, 0, p_.position_m.x(), p_.position_m.y()))
                       : 0.0;
}

CumminsVesselBlock::Dynamics CumminsVesselBlock::dynamics(const core::StepContext& c,
                                                          core::ConstStateView x) const {
  Dynamics d;
  const core::Vec3 pos = v3(x[position_]);
  const core::Vec3 att = v3(x[attitude_]);
  const auto vs = x[velocity_];
  core::Vec6 nu;
  for (int i = 0; i < 6; ++i) nu[i] = vs[static_cast<std::size_t>(i)];
  const double psi = att.z();
  const double u = nu[0], v = nu[1], r = nu[5];

  core::Vec6 f = core::Vec6::Zero();
  // Radiation memory (Cummins 1962; Perez & Fossen 2008 state-space form)
  if (has_radiation_state_) f -= radiation_.output(x[radiation_state_]);
  // Hydrostatic restoring of the linear perturbations (REFERENCES.md sec. 1, C x)
  core::Vec6 eta_p = core::Vec6::Zero();
  eta_p[2] = pos.z();
  eta_p[3] = att.x();
  eta_p[4] = att.y();
  f -= stiffness_ * eta_p;
  // Viscous damping, linear and quadratic (Fossen 2011 sec. 6.4)
  for (int i = 0; i < 6; ++i)
    f[i] -= p_.linear_damping[i] * nu[i] + p_.quadratic_damping[i] * std::abs(nu[i]) * nu[i];
  // Manoeuvring Coriolis-centripetal terms of M = M_RB + A_inf, 3 DOF (Fossen 2011 eq. 6.43)
  const double m11 = mass_(0, 0), m22 = mass_(1, 1), m26 = mass_(1, 5);
  f[0] -= -(m22 * v + m26 * r) * r;
  f[1] -= m11 * u * r;
  f[5] -= (m22 * v + m26 * r) * u - m11 * u * v;
  // First-order wave excitation
  if (!waves_.empty())
    f += waves_.force(c.time(), pos.x(), pos.y(), psi, u, &d.wave_elevation_m);
  else if (sea_)
    d.wave_elevation_m = sea_->elevation_at(c.time(), pos.x(), pos.y());
  // Calm-water resistance
  f[0] += resistance_.surge_force_n(u);
  // External loads: global frame, moment about the reference point -> seakeeping frame
  const core::Wrench ext = c.input_wrench(wrench_in_);
  const Eigen::Matrix3d rz = Eigen::AngleAxisd(psi, core::Vec3::UnitZ()).toRotationMatrix();
  f.head<3>() += rz.transpose() * ext.force;
  f.tail<3>() += rz.transpose() * ext.moment;
  // Speed controller
  if (p_.speed_control.enabled) {
    const double ff = resistance_.resistance_n(p_.speed_control.set_speed_m_s) +
                      p_.linear_damping[0] * p_.speed_control.set_speed_m_s;
    const SpeedControlOutput s = speed_control(p_.speed_control, u, x[speed_i_][0], ff);
    d.thrust_n = s.thrust_n;
    d.speed_integral_rate = s.integral_rate_m_s;
    f[0] += s.thrust_n;
  }
  // Heading controller with LOS guidance
  if (p_.heading_control.enabled) {
    double psi_d = p_.heading_control.set_heading_rad;
    if (p_.waypoints.enabled()) {
      const auto seg = static_cast<std::size_t>(x[segment_][0]);
      const LosResult los = line_of_sight(p_.waypoints, seg, pos.x(), pos.y());
      psi_d = los.desired_heading_rad;
      d.cross_track_m = los.cross_track_m;
    }
    const HeadingControlOutput h =
        heading_control(p_.heading_control, psi, psi_d, r, x[heading_i_][0]);
    d.yaw_moment_n_m = h.yaw_moment_n_m;
    d.heading_integral_rate = h.integral_rate_rad;
    f[5] += h.yaw_moment_n_m;
  }
  if (p_.towing.enabled) {
    // Surge prescribed: solve the other five rows for their accelerations, then the tow force
    // is what the surge row lacks: F_tow = M_0. nu' - f_0.
    // Prescribed u(t) with constraint stabilisation (Baumgarte 1972, Comput. Methods Appl.
    // Mech. Eng. 1): u' = U'(t) + (U(t) - u) / tau, tau = 1 s, so that integration error and the
    // ramp's kink do not leave a lasting speed offset.
    const double a0 = tow_acceleration(c.time()) + (tow_speed(c.time()) - u) / 1.0;
    Eigen::Matrix<double, 5, 1> rhs;
    for (int a = 0; a < 5; ++a) rhs[a] = f[a + 1] - mass_(a + 1, 0) * a0;
    const Eigen::Matrix<double, 5, 1> acc = towed_inv_ * rhs;
    d.acceleration[0] = a0;
    d.acceleration.tail<5>() = acc;
    d.tow_force_n = mass_.row(0).dot(d.acceleration) - f[0];
  } else {
    d.acceleration = mass_inv_ * f;
  }
  return d;
}

void CumminsVesselBlock::outputs(const core::StepContext& c, core::ConstStateView x,
                                 core::OutputView y) const {
  const Dynamics d = dynamics(c, x);
  const core::Vec3 pos = v3(x[position_]);
  const core::Vec3 att = v3(x[attitude_]);
  const auto vs = x[velocity_];
  const core::Quat q = attitude_quat(att.x(), att.y(), att.z());
  const Eigen::Matrix3d rz = Eigen::AngleAxisd(att.z(), core::Vec3::UnitZ()).toRotationMatrix();
  const core::Pose pose{pos, q};
  // nu is in the heading frame, so the global twist is R_z(psi) nu (angular: linearised rates)
  const core::Twist tw{rz * core::Vec3(vs[0], vs[1], vs[2]), rz * core::Vec3(vs[3], vs[4], vs[5])};
  y.set(pose_out_, pose);
  y.set(twist_out_, tw);
  y.set(cog_out_, pose.to_global(p_.cog_m));
  y.set(speed_out_, std::hypot(tw.linear.x(), tw.linear.y()));
  y.set(heading_out_, att.z());
  y.set(euler_out_, att);
  y.set(thrust_out_, d.thrust_n);
  y.set(yaw_out_, d.yaw_moment_n_m);
  y.set(tow_out_, d.tow_force_n);
  y.set(eta_out_, d.wave_elevation_m);
  y.set(xte_out_, d.cross_track_m);
  const core::Vec3 tip = pose.to_global(p_.crane_tip_m);
  y.set(tip_pose_out_, core::Pose{tip, q});
  y.set(tip_twist_out_, core::Twist{tw.velocity_at(pos, tip), tw.angular});
}

void CumminsVesselBlock::derivatives(const core::StepContext& c, core::ConstStateView x,
                                     core::StateView dx) const {
  const Dynamics d = dynamics(c, x);
  const auto vs = x[velocity_];
  const double psi = x[attitude_][2];
  const double cp = std::cos(psi), sp = std::sin(psi);
  auto dp = dx[position_];
  dp[0] = vs[0] * cp - vs[1] * sp;  // horizontal kinematics in the global frame (Fossen eq. 2.x)
  dp[1] = vs[0] * sp + vs[1] * cp;
  dp[2] = vs[2];
  auto da = dx[attitude_];
  da[0] = vs[3];  // linear roll and pitch rates; yaw rate exact in the heading frame
  da[1] = vs[4];
  da[2] = vs[5];
  auto dv = dx[velocity_];
  for (int i = 0; i < 6; ++i) dv[static_cast<std::size_t>(i)] = d.acceleration[i];
  if (has_radiation_state_) {
    core::Vec6 nu;
    for (int i = 0; i < 6; ++i) nu[i] = vs[static_cast<std::size_t>(i)];
    radiation_.derivatives(x[radiation_state_], nu, dx[radiation_state_]);
  }
  dx[speed_i_][0] = d.speed_integral_rate;
  dx[heading_i_][0] = d.heading_integral_rate;
  dx[segment_][0] = 0.0;
}

core::EventResult CumminsVesselBlock::after_step(const core::StepContext&, core::StateBuffer& x) {
  core::EventResult r;
  if (!p_.waypoints.enabled()) return r;
  std::vector<double>& seg = x[segment_];
  const std::vector<double>& pos = x[position_];
  const auto k = static_cast<std::size_t>(seg[0]);
  const std::size_t next = advance_segment(p_.waypoints, k, pos[0], pos[1]);
  if (next != k) {
    seg[0] = static_cast<double>(next);
    r.state_changed = true;
  }
  return r;
}

}  // namespace icesim::vessel
