#include "ice/ice_field_block.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

#include "core/errors.hpp"
#include "core/rigid_body_dynamics.hpp"
#include "core/triangle_mesh.hpp"
#include "hydro/wetted_surface.hpp"

namespace icesim::ice {

namespace {

std::shared_ptr<const core::WaterKinematics> require_water(
    std::shared_ptr<const core::WaterKinematics> w) {
  if (!w) throw core::InputError("ice_field: needs the water (an `environment` section)");
  return w;
}

core::Quat quat_at(std::span<const double> q, std::size_t i) {
  return core::Quat(q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]);
}

core::Vec3 vec_at(std::span<const double> v, std::size_t i) {
  return {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
}

}  // namespace

IceFieldBlock::IceFieldBlock(std::string name, const IceFieldParams& p,
                             std::shared_ptr<const core::WaterKinematics> water)
    : IceFieldBlock(std::move(name), make_floe_field(p), p, std::move(water)) {}

IceFieldBlock::IceFieldBlock(std::string name, const FloeField& field, const IceFieldParams& p,
                             std::shared_ptr<const core::WaterKinematics> water)
    : core::Block(std::move(name)),
      p_(p),
      water_(require_water(std::move(water))),
      hydro_(*water_, p.hydro) {
  p_.validate();
  if (field.size() == 0) throw core::InputError("field: expected at least one floe");
  build(field);
}

void IceFieldBlock::build(const FloeField& field) {
  const std::size_t n = field.size();
  const double rho_w = water_->water_density();
  shapes_.reserve(n);
  core::Polygon2 outline;
  for (std::size_t i = 0; i < n; ++i) {
    field.outline(i, outline);
    shapes_.emplace_back(outline, field.thickness_m(i), p_.density_kg_m3);
    const FloeShape& s = shapes_.back();
    hydro::FloeHydroGeometry g{s.mesh(), s.outline_m(), s.thickness_m(), s.mass_kg()};
    hydro_.add_floe(g);
    const hydro::FloeAddedMass& a = hydro_.added_mass(i);
    mass_.push_back(s.mass_kg());
    meff_x_.push_back(s.mass_kg() + a.translation_kg.x());
    meff_y_.push_back(s.mass_kg() + a.translation_kg.y());
    meff_z_.push_back(s.mass_kg() + a.translation_kg.z());
    const core::Mat3 ie = s.inertia_kg_m2() + core::Mat3(a.rotation_kg_m2.asDiagonal());
    inertia_eff_.push_back(ie);
    inv_inertia_eff_.push_back(ie.inverse());
    // Hydrostatic stiffness of the level prism: C33 = rho g A_wp, C44 = rho g (I_xx,wp + V (z_B -
    // z_G)) = rho g V GM_T with z_B - z_G = d/2 - t/2 (Faltinsen 1990, ch. 2), likewise C55.
    const core::AreaMoments am = core::area_moments(s.outline_m());
    const double d = hydro_.draught_m(i), rho_g = rho_w * water_->gravity();
    const double vz = am.area_m2 * d * 0.5 * (d - s.thickness_m());
    c33_.push_back(rho_g * am.area_m2);
    c44_.push_back(rho_g * (am.ixx_m4 + vz));
    c55_.push_back(rho_g * (am.iyy_m4 + vz));
    const core::Vec2& c = s.outline_centroid_m();
    initial_position_.emplace_back(c.x(), c.y(), s.free_floating_centre_height_m(rho_w));
  }
  const bool rec = p_.record_states;
  position_ = declare_state("floe_position", 3 * n, "m", rec);
  orientation_ = declare_state("floe_orientation", 4 * n, "1", rec);
  velocity_ = declare_state("floe_velocity", 3 * n, "m/s", rec);
  angular_velocity_ = declare_state("floe_angular_velocity", 3 * n, "rad/s", rec);
  count_out_ = declare_output("floe_count", core::PortType::kScalar, "1");
  mean_speed_out_ = declare_output("mean_speed", core::PortType::kScalar, "m/s");
  max_speed_out_ = declare_output("max_speed", core::PortType::kScalar, "m/s");
  energy_out_ = declare_output("kinetic_energy", core::PortType::kScalar, "J");
  for (auto* w : {&hydro_force_, &hydro_moment_, &contact_force_, &contact_moment_})
    w->assign(3 * n, 0.0);
  if (p_.contact_enabled) {
    std::vector<core::ConvexPolyhedron> polys;
    std::vector<core::Mat3> inertia;
    polys.reserve(n);
    for (const FloeShape& s : shapes_) {
      const core::Polygon2& o = s.outline_m();
      polys.push_back(
          core::ConvexPolyhedron::from_prism(std::vector<Eigen::Vector2d>(o.begin(), o.end()),
                                             -0.5 * s.thickness_m(), 0.5 * s.thickness_m()));
      inertia.push_back(s.inertia_kg_m2());
    }
    contact_ =
        std::make_unique<ContactPipeline>(std::move(polys), mass_, std::move(inertia), p_.contact);
    for (auto* v :
         {&sx_, &sy_, &sz_, &sqw_, &sqx_, &sqy_, &sqz_, &svx_, &svy_, &svz_, &swx_, &swy_, &swz_})
      v->assign(n, 0.0);
    contacts_out_ = declare_output("contact_count", core::PortType::kScalar, "1", true);
    if (!p_.hull_mesh_file.empty()) {
      has_hull_ = has_hull_pose_ = true;
      contact_->add_hull(core::read_mesh(p_.hull_mesh_file));
      hull_pose_.assign(1, core::Pose{});
      hull_twist_.assign(1, core::Twist{});
      hull_pose_in_ = declare_input("hull_pose", core::PortType::kPose);
      hull_twist_in_ = declare_input("hull_twist", core::PortType::kTwist);
      // Feedthrough: the ice load depends on where the hull is now.
      hull_wrench_out_ = declare_output("hull_wrench", core::PortType::kWrench, "", true);
    }
  }
  if (!p_.regions.empty()) {
    if (!has_hull_pose_) {
      has_hull_pose_ = true;
      hull_pose_in_ = declare_input("hull_pose", core::PortType::kPose);
    }
    for (const DetectionRegion& r : p_.regions)
      region_out_.push_back(
          declare_output("floes_in_" + r.name, core::PortType::kScalar, "1", true));
    region_counts_.assign(p_.regions.size(), 0.0);
  }
  if (p_.active.enabled) {
    if (!has_hull_pose_) {
      has_hull_pose_ = true;
      hull_pose_in_ = declare_input("hull_pose", core::PortType::kPose);
    }
    is_active_.assign(n, 0);
    active_ids_.reserve(n);
    next_ids_.reserve(n);
    active_out_ = declare_output("active_floe_count", core::PortType::kScalar, "1", true);
  }
  held_z_.assign(n, 0.0);
  held_q_.assign(4 * n, 0.0);
}

core::Vec3 IceFieldBlock::effective_mass_kg(std::size_t i) const {
  return {meff_x_[i], meff_y_[i], meff_z_[i]};
}

void IceFieldBlock::initial_state(core::StateView x) const {
  auto pos = x[position_], q = x[orientation_], v = x[velocity_], w = x[angular_velocity_];
  for (std::size_t i = 0; i < floe_count(); ++i) {
    for (int d = 0; d < 3; ++d) {
      pos[3 * i + d] = initial_position_[i][d];
      v[3 * i + d] = p_.drift_velocity_m_s[d];  // level floes: body = global axes
      w[3 * i + d] = 0.0;
    }
    q[4 * i] = 1.0;
    q[4 * i + 1] = q[4 * i + 2] = q[4 * i + 3] = 0.0;
    if (p_.start_with_the_water) set_moving_with_the_water(0.0, i, pos, q, v, w);
  }
}

double IceFieldBlock::kinetic_energy_j(core::ConstStateView x, std::size_t i) const {
  const core::Vec3 v = vec_at(x[velocity_], i), w = vec_at(x[angular_velocity_], i);
  return 0.5 * v.dot(effective_mass_kg(i).cwiseProduct(v)) + 0.5 * w.dot(inertia_eff_[i] * w);
}

double IceFieldBlock::calm_potential_energy_j(core::ConstStateView x, std::size_t i) const {
  const core::Pose pose{vec_at(x[position_], i), quat_at(x[orientation_], i).normalized()};
  const hydro::SubmergedMoments s = hydro::calm_water_submerged(hydro_.panel_mesh(i), pose);
  const double g = water_->gravity();
  // Weight m g z_G plus the buoyancy potential rho g integral of (-z) dV, whose gradient is the
  // hydrostatic force (Archimedes; e.g. Faltinsen 1990, "Sea Loads", sec. 2.1).
  return mass_[i] * g * pose.position.z() + water_->water_density() * g * s.depth_integral_m4;
}

bool IceFieldBlock::select_active(const core::Pose& vessel,
                                  std::span<const double> positions) const {
  select_active_floes(p_.active, vessel, positions, next_ids_);
  entered_ids_.clear();
  if (active_selected_ && next_ids_ == active_ids_) return false;
  // The floes that enter now (in the new list, not in the old; both ascend).
  if (active_selected_) {
    std::set_difference(next_ids_.begin(), next_ids_.end(), active_ids_.begin(), active_ids_.end(),
                        std::back_inserter(entered_ids_));
  }
  active_selected_ = true;
  active_ids_.swap(next_ids_);
  std::fill(is_active_.begin(), is_active_.end(), std::uint8_t{0});
  for (const std::uint32_t i : active_ids_) is_active_[i] = 1;
  hydro_.set_active_floes(active_ids_);
  if (contact_) contact_->set_active_floes(active_ids_);
  // The held wrench of a floe that just entered is stale (or was never computed).
  hydro_interval_index_ = -1;
  return true;
}

void IceFieldBlock::ensure_active_selected(const core::StepContext& c,
                                           core::ConstStateView x) const {
  if (p_.active.enabled && !active_selected_)
    select_active(c.input_pose(hull_pose_in_), x[position_]);
}

void IceFieldBlock::outputs(const core::StepContext& c, core::ConstStateView x,
                            core::OutputView y) const {
  ensure_active_selected(c, x);
  const std::size_t n = floe_count(), na = active_floe_count();
  const auto v = x[velocity_];
  double sum = 0.0, mx = 0.0, ke = 0.0;
  for (std::size_t k = 0; k < na; ++k) {
    const std::size_t i = active_floe(k);
    const double s = vec_at(v, i).norm();
    sum += s;
    mx = std::max(mx, s);
    ke += kinetic_energy_j(x, i);
  }
  y.set(count_out_, static_cast<double>(n));
  if (p_.active.enabled) y.set(active_out_, static_cast<double>(na));
  y.set(mean_speed_out_, na > 0 ? sum / static_cast<double>(na) : 0.0);
  y.set(max_speed_out_, mx);
  y.set(energy_out_, ke);
  compute_contact_forces(c, x);
  if (contact_) {
    y.set(contacts_out_,
          static_cast<double>(contact_out_.floe_floe_contacts + contact_out_.floe_hull_contacts));
    if (has_hull_) y.set(hull_wrench_out_, contact_out_.hull_wrench[0]);
  }
  if (!region_out_.empty()) {
    core::Pose vessel = c.input_pose(hull_pose_in_);
    count_floes_in_regions(p_.regions, vessel, x[position_], region_counts_);
    for (std::size_t k = 0; k < region_out_.size(); ++k) y.set(region_out_[k], region_counts_[k]);
  }
}

void IceFieldBlock::fill_contact_state(core::ConstStateView x) const {
  const auto pos = x[position_], q = x[orientation_], v = x[velocity_], w = x[angular_velocity_];
  // Only the active floes: the pipeline reads no other.
  for (std::size_t k = 0; k < active_floe_count(); ++k) {
    const std::size_t i = active_floe(k);
    const core::Quat qi =
        core::Quat(q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]).normalized();
    // The pipeline works in the global frame; the states hold body-frame velocities.
    const core::Vec3 vg = qi * core::Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
    const core::Vec3 wg = qi * core::Vec3(w[3 * i], w[3 * i + 1], w[3 * i + 2]);
    sx_[i] = pos[3 * i];
    sy_[i] = pos[3 * i + 1];
    sz_[i] = pos[3 * i + 2];
    sqw_[i] = qi.w();
    sqx_[i] = qi.x();
    sqy_[i] = qi.y();
    sqz_[i] = qi.z();
    svx_[i] = vg.x();
    svy_[i] = vg.y();
    svz_[i] = vg.z();
    swx_[i] = wg.x();
    swy_[i] = wg.y();
    swz_[i] = wg.z();
  }
}

void IceFieldBlock::read_hull_inputs(const core::StepContext& c) const {
  if (!has_hull_) return;
  hull_pose_[0] = c.input_pose(hull_pose_in_);
  hull_pose_[0].orientation.normalize();
  hull_twist_[0] = c.input_twist(hull_twist_in_);
}

void IceFieldBlock::compute_contact_forces(const core::StepContext& c,
                                           core::ConstStateView x) const {
  if (!contact_) return;
  fill_contact_state(x);
  read_hull_inputs(c);
  const FloeSoA floes{sx_, sy_, sz_, sqw_, sqx_, sqy_, sqz_, svx_, svy_, svz_, swx_, swy_, swz_};
  // Trial stages integrate the tangential springs from the last committed (accepted) state.
  contact_->evaluate(floes, hull_pose_, hull_twist_, c.time() - c.step_start(), contact_out_);
  const auto q = x[orientation_];
  for (std::size_t k = 0; k < active_floe_count(); ++k) {
    const std::size_t i = active_floe(k);
    const core::Quat qi =
        core::Quat(q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]).normalized();
    // derivatives() works in the body frame.
    const core::Vec3 f =
        qi.conjugate() * core::Vec3(contact_out_.fx[i], contact_out_.fy[i], contact_out_.fz[i]);
    const core::Vec3 m =
        qi.conjugate() * core::Vec3(contact_out_.tx[i], contact_out_.ty[i], contact_out_.tz[i]);
    for (int d = 0; d < 3; ++d) {
      contact_force_[3 * i + d] = f[d];
      contact_moment_[3 * i + d] = m[d];
    }
  }
}

void IceFieldBlock::commit_step(const core::StepContext& c, core::ConstStateView x) {
  fill_contact_state(x);
  read_hull_inputs(c);
  const FloeSoA floes{sx_, sy_, sz_, sqw_, sqx_, sqy_, sqz_, svx_, svy_, svz_, swx_, swy_, swz_};
  contact_->commit(floes, hull_pose_, hull_twist_, c.step_size());
}

core::EventResult IceFieldBlock::after_step(const core::StepContext& c, core::StateBuffer& x) {
  core::EventResult r;
  if (p_.active.enabled) {
    // Update times k * interval; the +1e-9 keeps a step ending on one from rounding below it.
    const auto k = static_cast<long>(std::floor(c.time() / p_.active.update_interval_s + 1e-9));
    if (k > active_update_index_) {
      active_update_index_ = k;
      // A new selection changes the right-hand side: restart the integrator (no stale stages).
      r.state_changed = select_active(c.input_pose(hull_pose_in_), x[position_]);
      for (const std::uint32_t i : entered_ids_)
        set_moving_with_the_water(c.time(), i, x[position_], x[orientation_], x[velocity_],
                                  x[angular_velocity_]);
    }
  }
  if (p_.stop_regions.empty() || c.time() < p_.stop_after_s) return r;
  count_floes_in_regions(p_.regions, c.input_pose(hull_pose_in_), x[position_], region_counts_);
  for (std::size_t k : p_.stop_regions)
    if (region_counts_[k] > 0.0) return r;
  r.stop = true;
  r.message = "no floe left in the stop_when_empty regions: the field has passed";
  return r;
}

void IceFieldBlock::set_moving_with_the_water(double t, std::size_t i, std::span<double> pos,
                                              std::span<double> q, std::span<double> v,
                                              std::span<double> w) const {
  // Level (the yaw kept), the heave at the local surface, the velocity the drift plus the waves'
  // orbital velocity at the floe's centre: the state the undisturbed floes settle into once
  // their start-up transient has decayed. With the floe's drag as the only damping of that
  // transient (decay times of tens of seconds), a floe started at the drift velocity keeps a
  // velocity offset of the orbital speed, different from its neighbours' if they started at
  // another wave phase (floes entering the active region at different times), and they collide.
  const double px = pos[3 * i], py = pos[3 * i + 1];
  const double z = initial_position_[i].z() + water_->elevation_at(t, px, py);
  double u[1], vv[1], ww[1], ax[1], ay[1], az[1], pd[1];
  water_->kinematics(t, std::span<const double>(&px, 1), std::span<const double>(&py, 1),
                     std::span<const double>(&z, 1), u, vv, ww, ax, ay, az, pd);
  const core::Vec3 orbital = core::Vec3(u[0], vv[0], ww[0]) - water_->current();
  const double yaw = horizontal_yaw_rad(quat_at(q, i).normalized());
  const core::Quat level(Eigen::AngleAxisd(yaw, core::Vec3::UnitZ()));
  const core::Vec3 vb = level.conjugate() * (p_.drift_velocity_m_s + orbital);
  pos[3 * i + 2] = z;
  q[4 * i] = level.w();
  q[4 * i + 1] = level.x();
  q[4 * i + 2] = level.y();
  q[4 * i + 3] = level.z();
  for (int d = 0; d < 3; ++d) {
    v[3 * i + d] = vb[d];
    w[3 * i + d] = 0.0;
  }
}

double IceFieldBlock::stable_step_limit() const {
  return contact_ ? contact_->stable_step_s(nullptr) : std::numeric_limits<double>::infinity();
}

std::string IceFieldBlock::stable_step_reason() const {
  std::string reason;
  if (contact_) contact_->stable_step_s(&reason);
  return reason;
}

std::vector<core::FinalDataset> IceFieldBlock::final_datasets() const {
  if (!contact_ || !has_hull_) return {};
  const auto& loads = contact_->panel_loads(0);
  core::FinalDataset normal{"hull_panel_normal_impulse", {}, {loads.size()}, "N s"};
  core::FinalDataset tangential{"hull_panel_tangential_impulse", {}, {loads.size()}, "N s"};
  core::FinalDataset work{"hull_panel_shear_work", {}, {loads.size()}, "J"};
  for (const PanelLoads& l : loads) {
    normal.data.push_back(l.normal_impulse_n_s);
    tangential.data.push_back(l.tangential_impulse_n_s);
    work.data.push_back(l.shear_work_j);
  }
  return {normal, tangential, work};
}

void IceFieldBlock::update_hydro(const core::StepContext& c, core::ConstStateView x) const {
  if (p_.hydro_interval_s > 0.0) {
    // Interval of the step start (+1e-9 so that a start on a multiple of the interval is not
    // pushed into the previous interval by rounding).
    const long index = static_cast<long>(std::floor(c.step_start() / p_.hydro_interval_s + 1e-9));
    if (index == hydro_interval_index_) return;
    hydro_interval_index_ = index;
    const auto pos = x[position_], q = x[orientation_];
    for (std::size_t i = 0; i < floe_count(); ++i) held_z_[i] = pos[3 * i + 2];
    std::copy(q.begin(), q.end(), held_q_.begin());
  }
  hydro_.compute(c.time(), x[position_], x[orientation_], x[velocity_], x[angular_velocity_],
                 hydro_force_, hydro_moment_);
}

void IceFieldBlock::derivatives(const core::StepContext& c, core::ConstStateView x,
                                core::StateView dx) const {
  ensure_active_selected(c, x);
  update_hydro(c, x);
  const std::size_t n = floe_count();
  const auto pos_in = x[orientation_];
  const auto v_in = x[velocity_], w_in = x[angular_velocity_];
  auto dp = dx[position_], dq = dx[orientation_], dv = dx[velocity_], dw = dx[angular_velocity_];
  const double g = water_->gravity();
  const bool correct = p_.hydro_interval_s > 0.0 && p_.hold_restoring_correction;
  const bool masked = p_.active.enabled;
  for (std::size_t i = 0; i < n; ++i) {
    if (masked && is_active_[i] == 0) {
      // Dormant: carried with the drift, attitude, heave and velocity states frozen.
      for (int d = 0; d < 3; ++d) {
        dp[3 * i + d] = p_.drift_velocity_m_s[d];
        dv[3 * i + d] = dw[3 * i + d] = 0.0;
      }
      dq[4 * i] = dq[4 * i + 1] = dq[4 * i + 2] = dq[4 * i + 3] = 0.0;
      continue;
    }
    const double qw = pos_in[4 * i], qx = pos_in[4 * i + 1], qy = pos_in[4 * i + 2],
                 qz = pos_in[4 * i + 3];
    const double n2 = qw * qw + qx * qx + qy * qy + qz * qz;
    const core::Quat q = core::Quat(qw, qx, qy, qz).normalized();
    const core::Vec3 v = vec_at(v_in, i), w = vec_at(w_in, i);
    // Weight in the body frame.
    const core::Vec3 weight_b = q.conjugate() * core::Vec3(0.0, 0.0, -mass_[i] * g);
    core::Vec3 f = vec_at(hydro_force_, i) + vec_at(contact_force_, i) + weight_b;
    core::Vec3 m = vec_at(hydro_moment_, i) + vec_at(contact_moment_, i);
    if (correct) {
      // Linear hydrostatic correction of the held wrench (see the header): heave along global z,
      // roll and pitch from the small rotation q_held^-1 q in the body frame.
      const double dz = x[position_][3 * i + 2] - held_z_[i];
      f += q.conjugate() * core::Vec3(0.0, 0.0, -c33_[i] * dz);
      const core::Quat qh =
          core::Quat(held_q_[4 * i], held_q_[4 * i + 1], held_q_[4 * i + 2], held_q_[4 * i + 3])
              .normalized();
      const core::Quat dq_rel = qh.conjugate() * q;
      const double sgn = dq_rel.w() < 0.0 ? -1.0 : 1.0;
      m.x() -= c44_[i] * 2.0 * sgn * dq_rel.x();
      m.y() -= c55_[i] * 2.0 * sgn * dq_rel.y();
    }
    const core::Vec3 mv(meff_x_[i] * v.x(), meff_y_[i] * v.y(), meff_z_[i] * v.z());
    // Kirchhoff's equations with diagonal added mass (Newman 1977, sec. 4.13; see the header).
    const core::Vec3 a = f - w.cross(mv);
    const core::Vec3 alpha = inv_inertia_eff_[i] * (m - w.cross(inertia_eff_[i] * w) - v.cross(mv));
    const core::Vec3 pdot = q * v;  // as core/rigid_body_dynamics.hpp (Fossen 2011)
    for (int d = 0; d < 3; ++d) {
      dp[3 * i + d] = pdot[d];
      dw[3 * i + d] = alpha[d];
    }
    dv[3 * i] = a.x() / meff_x_[i];
    dv[3 * i + 1] = a.y() / meff_y_[i];
    dv[3 * i + 2] = a.z() / meff_z_[i];
    // dq/dt = 1/2 q (x) [0, w] with the Baumgarte term of core/rigid_body_dynamics.hpp.
    const double k = core::kQuaternionStabilisation * (n2 - 1.0);
    dq[4 * i] = 0.5 * (-qx * w.x() - qy * w.y() - qz * w.z()) - k * qw;
    dq[4 * i + 1] = 0.5 * (qw * w.x() + qy * w.z() - qz * w.y()) - k * qx;
    dq[4 * i + 2] = 0.5 * (qw * w.y() + qz * w.x() - qx * w.z()) - k * qy;
    dq[4 * i + 3] = 0.5 * (qw * w.z() + qx * w.y() - qy * w.x()) - k * qz;
  }
}

}  // namespace icesim::ice
