#include "gear/cable_block.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"

namespace icesim::gear {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

CableBlock::CableBlock(std::string name, CableParams p,
                       std::shared_ptr<const core::WaterKinematics> water)
    : Block(std::move(name)), p_(std::move(p)), water_(std::move(water)) {
  p_.validate();
  if (water_) {
    g_ = water_->gravity();
    rho_ = water_->water_density();
  } else {
    g_ = p_.gravity_m_s2;
  }
  bed_z_ = p_.seabed.z_m;
  if (std::isnan(bed_z_) && water_ && std::isfinite(water_->water_depth()))
    bed_z_ = -water_->water_depth();
  bed_ = p_.seabed.enabled && std::isfinite(bed_z_);

  for (const CableSection& s : p_.sections) {
    for (int k = 0; k < s.segments; ++k) {
      seg_l0_.push_back(s.segment_length_m);
      seg_.nominal.push_back(s.segment_length_m);
      seg_.ea.push_back(s.axial_stiffness_n);
      seg_.c_int.push_back(s.internal_damping_n_s);
      seg_.mu.push_back(s.mass_per_length_kg_m);
      seg_.area.push_back(0.25 * kPi * s.diameter_m * s.diameter_m);
      // Drag per unit length: normal 1/2 rho Cdn d, tangential 1/2 rho Cdt pi d
      // (Hall & Goupee 2015 eqs. 6-7).
      seg_.cdn.push_back(0.5 * rho_ * s.normal_drag_coefficient * s.diameter_m);
      seg_.cdt.push_back(0.5 * rho_ * s.tangential_drag_coefficient * kPi * s.diameter_m);
      seg_.can.push_back(s.normal_added_mass_coefficient);
      seg_.cat.push_back(s.tangential_added_mass_coefficient);
    }
  }
  const std::size_t n = seg_l0_.size() + 1;
  pm_mass_.assign(n, 0.0);
  pm_volume_.assign(n, 0.0);
  pm_cda_.assign(n, 0.0);
  pm_ca_.assign(n, 0.0);
  for (const PointMass& m : p_.point_masses) {
    if (m.node >= static_cast<int>(n))
      throw core::InputError("point_masses.node: expected a node index below " + std::to_string(n) +
                             ", got " + std::to_string(m.node));
    const auto i = static_cast<std::size_t>(m.node);
    pm_mass_[i] += m.mass_kg;
    pm_volume_[i] += m.volume_m3;
    pm_cda_[i] += 0.5 * rho_ * m.drag_coefficient * m.drag_area_m2;  // Morison drag, 1/2 rho Cd A
    pm_ca_[i] += m.added_mass_coefficient * m.volume_m3;             // Ca V (times rho later)
  }
  for (std::size_t j = 0; j < seg_l0_.size(); ++j) initial_mass_ += seg_.mu[j] * seg_l0_[j];
  for (double m : pm_mass_) initial_mass_ += m;

  // Stability limit over every configuration the winch can produce: a segment may shrink to
  // remove_fraction of its nominal length when hauling (it may become the top one after merges).
  {
    const bool hauling = p_.winch.enabled && p_.winch.speed_m_s > 0.0;
    const double f = hauling ? p_.winch.remove_fraction : 1.0;
    const bool paying = p_.winch.enabled && p_.winch.speed_m_s < 0.0;
    const double fi = paying ? std::min(f, p_.winch.insert_fraction - 1.0) : f;
    std::vector<double> m(n, 0.0), k(n - 1), c(n - 1), kb(n, 0.0), cb(n, 0.0);
    std::vector<char> fr(n, 1);
    for (std::size_t j = 0; j + 1 < n; ++j) {
      const double l = fi * seg_l0_[j];
      k[j] = seg_.ea[j] / l;
      c[j] = seg_.c_int[j] / l;
      m[j] += 0.5 * seg_.mu[j] * l;
      m[j + 1] += 0.5 * seg_.mu[j] * l;
      if (bed_) {
        const double d = std::sqrt(seg_.area[j] * 4.0 / kPi);
        for (std::size_t e : {j, j + 1}) {
          kb[e] += 0.5 * p_.seabed.stiffness_pa_m * d * seg_l0_[j];
          cb[e] += 0.5 * p_.seabed.damping_pa_s_m * d * seg_l0_[j];
        }
      }
    }
    for (std::size_t i = 0; i < n; ++i) m[i] += pm_mass_[i];
    fr[0] = p_.top_end == EndKind::kFree;
    fr[n - 1] = p_.bottom_end == EndKind::kFree;
    // std::span<const bool> needs contiguous bools (std::vector<bool> is not).
    std::unique_ptr<bool[]> fb(new bool[n]);
    for (std::size_t i = 0; i < n; ++i) fb[i] = fr[i] != 0;
    stable_ = cable_stable_step(m, k, c, kb, cb, std::span<const bool>(fb.get(), n));
  }

  pos_ = declare_state("node_position", 3 * n, "m", false, true);
  vel_ = declare_state("node_velocity", 3 * n, "m/s", false, true);
  top_len_ = declare_state("top_segment_length", 1, "m");
  hauled_ = declare_state("hauled_mass", 1, "kg");
  const bool attached = p_.top_end == EndKind::kAttached;
  if (attached) {
    pose_in_ = declare_input("top_pose", core::PortType::kPose);
    twist_in_ = declare_input("top_twist", core::PortType::kTwist);
  }
  wrench_out_ = declare_output("top_wrench", core::PortType::kWrench, "", attached);
  tension_out_ = declare_output("top_tension", core::PortType::kScalar, "N", attached);
  count_out_ = declare_output("node_count", core::PortType::kScalar, "1");
  length_out_ = declare_output("unstretched_length", core::PortType::kScalar, "m");
  entry_out_ = declare_output("water_entry", core::PortType::kVector3, "m", attached);
  mass_out_ = declare_output("total_mass", core::PortType::kScalar, "kg");
  hauled_out_ = declare_output("hauled_mass", core::PortType::kScalar, "kg");
  bed_out_ = declare_output("seabed_normal_force", core::PortType::kScalar, "N", attached);
  energy_out_ = declare_output("mechanical_energy", core::PortType::kScalar, "J", attached);
  resize_workspace();
}

void CableBlock::resize_workspace() {
  const std::size_t n = node_count();
  for (auto* v :
       {&w_.x,  &w_.y,  &w_.z,  &w_.vx,  &w_.vy, &w_.vz, &w_.u,  &w_.v,    &w_.w,   &w_.ax,
        &w_.ay, &w_.az, &w_.pd, &w_.eta, &w_.fx, &w_.fy, &w_.fz, &w_.mass, &w_.adn, &w_.adt})
    v->assign(n, 0.0);
  for (auto* v : {&w_.qx, &w_.qy, &w_.qz, &w_.tension}) v->assign(n - 1, 0.0);
  w_.key = nullptr;
}

void CableBlock::initial_state(core::StateView x) const {
  const std::size_t n = node_count();
  auto pos = x[pos_];
  auto vel = x[vel_];
  const core::Vec3 a = p_.top_position_m;
  const core::Vec3 b = p_.bottom_position_m;
  const double span = (b - a).norm();
  const double length = p_.unstretched_length_m();
  // Nodes on the straight line from the top towards the bottom point: spaced by their unstretched
  // lengths when the line does not reach (free bottom), squeezed to fit when it is slack.
  const double scale = (p_.bottom_end == EndKind::kFixed || span < length) ? span / length : 1.0;
  const core::Vec3 dir = span > 0 ? core::Vec3((b - a) / span) : core::Vec3(0, 0, -1);
  double s = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const core::Vec3 r = a + dir * (s * scale);
    pos[i] = r.x();
    pos[n + i] = r.y();
    pos[2 * n + i] = r.z();
    if (i + 1 < n) s += seg_l0_[i];
  }
  std::fill(vel.begin(), vel.end(), 0.0);
  x[top_len_][0] = seg_l0_[0];
  x[hauled_][0] = 0.0;
}

core::Vec3 CableBlock::top_point(const core::StepContext& c, core::Twist* twist,
                                 core::Pose* pose) const {
  const core::Pose ps = c.input_pose(pose_in_);
  const core::Twist tw = c.input_twist(twist_in_);
  const core::Vec3 p = ps.to_global(p_.attachment_point_m);
  if (twist) *twist = core::Twist{tw.velocity_at(ps.position, p), tw.angular};
  if (pose) *pose = ps;
  return p;
}

void CableBlock::compute(const core::StepContext& c, core::ConstStateView xs) const {
  const std::size_t n = node_count();
  const auto pos = xs[pos_];
  const auto vel = xs[vel_];
  if (pos.size() != 3 * n) throw core::RunError(name() + ": node state size mismatch");
  Work& w = w_;
  const double t = c.time();
  std::copy(pos.begin(), pos.begin() + static_cast<long>(n), w.x.begin());
  std::copy(pos.begin() + static_cast<long>(n), pos.begin() + static_cast<long>(2 * n),
            w.y.begin());
  std::copy(pos.begin() + static_cast<long>(2 * n), pos.end(), w.z.begin());
  std::copy(vel.begin(), vel.begin() + static_cast<long>(n), w.vx.begin());
  std::copy(vel.begin() + static_cast<long>(n), vel.begin() + static_cast<long>(2 * n),
            w.vy.begin());
  std::copy(vel.begin() + static_cast<long>(2 * n), vel.end(), w.vz.begin());
  // Prescribed ends.
  if (p_.top_end == EndKind::kFixed) {
    w.x[0] = p_.top_position_m.x();
    w.y[0] = p_.top_position_m.y();
    w.z[0] = p_.top_position_m.z();
    w.vx[0] = w.vy[0] = w.vz[0] = 0.0;
  } else if (p_.top_end == EndKind::kAttached) {
    core::Twist tw;
    const core::Vec3 tp = top_point(c, &tw, nullptr);
    w.x[0] = tp.x();
    w.y[0] = tp.y();
    w.z[0] = tp.z();
    w.vx[0] = tw.linear.x();
    w.vy[0] = tw.linear.y();
    w.vz[0] = tw.linear.z();
  }
  if (p_.bottom_end == EndKind::kFixed) {
    w.x[n - 1] = p_.bottom_position_m.x();
    w.y[n - 1] = p_.bottom_position_m.y();
    w.z[n - 1] = p_.bottom_position_m.z();
    w.vx[n - 1] = w.vy[n - 1] = w.vz[n - 1] = 0.0;
  }
  const double top_len = xs[top_len_][0];
  const double top_rate = winch_rate(t, top_len);

  // Water at all nodes in one batch call.
  if (water_) {
    water_->kinematics(t, w.x, w.y, w.z, w.u, w.v, w.w, w.ax, w.ay, w.az, w.pd);
    water_->elevation(t, w.x, w.y, w.eta);
  }

  std::fill(w.fx.begin(), w.fx.end(), 0.0);
  std::fill(w.fy.begin(), w.fy.end(), 0.0);
  std::fill(w.fz.begin(), w.fz.end(), 0.0);
  double energy = 0.0, mass_total = 0.0;
  // Segments: axial tension T = EA e + C_int de/dt for e > 0, else 0 (no compression);
  // Hall & Goupee 2015 eqs. 2-3.
  for (std::size_t j = 0; j + 1 < n; ++j) {
    const double l0 = j == 0 ? top_len : seg_l0_[j];
    const double dx = w.x[j + 1] - w.x[j], dy = w.y[j + 1] - w.y[j], dz = w.z[j + 1] - w.z[j];
    const double l = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double inv = l > 0 ? 1.0 / l : 0.0;
    const double qx = dx * inv, qy = dy * inv, qz = dz * inv;
    const double e = l / l0 - 1.0;
    double tension = 0.0;
    if (e > 0.0) {
      const double de = (qx * (w.vx[j + 1] - w.vx[j]) + qy * (w.vy[j + 1] - w.vy[j]) +
                         qz * (w.vz[j + 1] - w.vz[j])) /
                            l0 -
                        (j == 0 ? l / (l0 * l0) * top_rate : 0.0);  // d(l/l0)/dt, l0 may vary
      tension = std::fmax(0.0, seg_.ea[j] * e + seg_.c_int[j] * de);
      energy += 0.5 * seg_.ea[j] * e * e * l0;  // strain energy of a taut segment
    }
    w.qx[j] = qx;
    w.qy[j] = qy;
    w.qz[j] = qz;
    w.tension[j] = tension;
    w.fx[j] += tension * qx;
    w.fy[j] += tension * qy;
    w.fz[j] += tension * qz;
    w.fx[j + 1] -= tension * qx;
    w.fy[j + 1] -= tension * qy;
    w.fz[j + 1] -= tension * qz;
    mass_total += seg_.mu[j] * l0;
  }

  double bed_force = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    // Tributary halves of the adjacent segments (unstretched): mass, volume, drag, added mass.
    double m = pm_mass_[i], vol = pm_volume_[i], cdn = 0.0, cdt = 0.0, can = 0.0, cat = 0.0,
           dl = 0.0;
    for (int side = 0; side < 2; ++side) {
      if ((side == 0 && i == 0) || (side == 1 && i + 1 == n)) continue;
      const std::size_t j = side == 0 ? i - 1 : i;
      const double hl = 0.5 * (j == 0 ? top_len : seg_l0_[j]);
      m += seg_.mu[j] * hl;
      const double v = seg_.area[j] * hl;
      vol += v;
      cdn += seg_.cdn[j] * hl;
      cdt += seg_.cdt[j] * hl;
      can += seg_.can[j] * v;
      cat += seg_.cat[j] * v;
      dl += std::sqrt(seg_.area[j] * 4.0 / kPi) * hl;  // contact patch: diameter x length
    }
    mass_total += pm_mass_[i];
    // Tangent: along the neighbouring nodes (Hall & Goupee 2015 eq. 5), the segment at the ends.
    double tx, ty, tz;
    if (i == 0) {
      tx = w.qx[0], ty = w.qy[0], tz = w.qz[0];
    } else if (i + 1 == n) {
      tx = w.qx[n - 2], ty = w.qy[n - 2], tz = w.qz[n - 2];
    } else {
      tx = w.qx[i - 1] + w.qx[i], ty = w.qy[i - 1] + w.qy[i], tz = w.qz[i - 1] + w.qz[i];
      const double tn = std::sqrt(tx * tx + ty * ty + tz * tz);
      if (tn > 0) tx /= tn, ty /= tn, tz /= tn;
    }
    double fx = 0.0, fy = 0.0, fz = -m * g_;  // weight
    double adn = 0.0, adt = 0.0;
    energy += m * g_ * w.z[i];
    if (water_) {
      // Submerged share of the node: linear over one diameter around the local surface.
      const double d = std::sqrt(4.0 * seg_.area[std::min(i, n - 2)] / kPi);
      const double depth = w.eta[i] - w.z[i];
      const double s = d > 0 ? std::clamp(depth / d + 0.5, 0.0, 1.0) : (depth > 0 ? 1.0 : 0.0);
      if (s > 0.0) {
        fz += s * rho_ * g_ * vol;  // buoyancy (Archimedes)
        const double rx = w.u[i] - w.vx[i], ry = w.v[i] - w.vy[i], rz = w.w[i] - w.vz[i];
        const double rt = rx * tx + ry * ty + rz * tz;
        const double rtx = rt * tx, rty = rt * ty, rtz = rt * tz;
        const double rnx = rx - rtx, rny = ry - rty, rnz = rz - rtz;
        const double rn = std::sqrt(rnx * rnx + rny * rny + rnz * rnz);
        const double rtabs = std::abs(rt);
        const double r = std::sqrt(rx * rx + ry * ry + rz * rz);
        // Drag: Hall & Goupee 2015 eqs. 6-7 on the line, Morison (DNV-RP-C205 eq. 6.1) on
        // point masses, all in the relative velocity.
        const double kn = s * (cdn * rn + pm_cda_[i] * r);
        const double kt = s * (cdt * rtabs + pm_cda_[i] * r);
        fx += kn * rnx + kt * rtx;
        fy += kn * rny + kt * rty;
        fz += kn * rnz + kt * rtz;
        // Fluid inertia: (1 + Ca) rho V a_water, normal and tangential (Morison; DNV-RP-C205
        // eq. 6.1); the Ca rho V part of the node's own acceleration goes to the mass matrix.
        adn = s * rho_ * (can + pm_ca_[i]);
        adt = s * rho_ * (cat + pm_ca_[i]);
        const double at = w.ax[i] * tx + w.ay[i] * ty + w.az[i] * tz;
        const double anx = w.ax[i] - at * tx, any = w.ay[i] - at * ty, anz = w.az[i] - at * tz;
        const double fi_n = s * rho_ * vol + adn, fi_t = s * rho_ * vol + adt;
        fx += fi_n * anx + fi_t * at * tx;
        fy += fi_n * any + fi_t * at * ty;
        fz += fi_n * anz + fi_t * at * tz;
      }
    }
    if (bed_) {
      const SeabedForce b = seabed_force(p_.seabed, bed_z_, dl, w.z[i], w.vx[i], w.vy[i], w.vz[i]);
      fx += b.fx;
      fy += b.fy;
      fz += b.fz;
      bed_force += b.fz;
    }
    if (p_.settling_damping_1_s > 0.0) {
      fx -= p_.settling_damping_1_s * m * w.vx[i];
      fy -= p_.settling_damping_1_s * m * w.vy[i];
      fz -= p_.settling_damping_1_s * m * w.vz[i];
    }
    w.fx[i] += fx;
    w.fy[i] += fy;
    w.fz[i] += fz;
    w.mass[i] = m;
    w.adn[i] = adn;
    w.adt[i] = adt;
    energy += 0.5 * m * (w.vx[i] * w.vx[i] + w.vy[i] * w.vy[i] + w.vz[i] * w.vz[i]);
    // Keep the tangent for the mass matrix in the (now unused) water acceleration slots.
    w.ax[i] = tx;
    w.ay[i] = ty;
    w.az[i] = tz;
  }
  // The top node's net load is what the line exerts on its support (the node's own inertia is
  // neglected: the support's acceleration is not an input).
  w.top_fx = w.fx[0];
  w.top_fy = w.fy[0];
  w.top_fz = w.fz[0];
  w.bed_force = bed_force;
  w.energy = energy;
  w.mass_total = mass_total;
  w.t = t;
  w.key = xs.all().data();
}

void CableBlock::outputs(const core::StepContext& c, core::ConstStateView x,
                         core::OutputView y) const {
  compute(c, x);
  const core::Vec3 f(w_.top_fx, w_.top_fy, w_.top_fz);
  core::Wrench wr{f, core::Vec3::Zero()};
  if (p_.top_end == EndKind::kAttached) {
    core::Pose ps;
    const core::Vec3 tp = top_point(c, nullptr, &ps);
    wr = core::Wrench::of_force_at(f, tp, ps.position);
  }
  y.set(wrench_out_, wr);
  y.set(tension_out_, f.norm());
  y.set(count_out_, static_cast<double>(node_count()));
  double len = x[top_len_][0];
  for (std::size_t j = 1; j < seg_l0_.size(); ++j) len += seg_l0_[j];
  y.set(length_out_, len);
  y.set(entry_out_, water_entry_point(w_.x, w_.y, w_.z));
  y.set(mass_out_, w_.mass_total);
  y.set(hauled_out_, x[hauled_][0]);
  y.set(bed_out_, w_.bed_force);
  y.set(energy_out_, w_.energy);
}

void CableBlock::derivatives(const core::StepContext& c, core::ConstStateView x,
                             core::StateView dx) const {
  if (w_.key != x.all().data() || w_.t != c.time()) compute(c, x);
  const std::size_t n = node_count();
  auto dp = dx[pos_];
  auto dv = dx[vel_];
  const Work& w = w_;
  for (std::size_t i = 0; i < n; ++i) {
    dp[i] = w.vx[i];
    dp[n + i] = w.vy[i];
    dp[2 * n + i] = w.vz[i];
    const bool prescribed = (i == 0 && p_.top_end != EndKind::kFree) ||
                            (i + 1 == n && p_.bottom_end == EndKind::kFixed);
    if (prescribed) {
      dv[i] = dv[n + i] = dv[2 * n + i] = 0.0;
      continue;
    }
    // Mass matrix m I + a_n (I - t t^T) + a_t t t^T = alpha I + beta t t^T, inverted in closed
    // form (Sherman-Morrison): (1/alpha) (I - beta / (alpha + beta) t t^T).
    const double tx = w.ax[i], ty = w.ay[i], tz = w.az[i];
    const double alpha = w.mass[i] + w.adn[i];
    const double beta = w.adt[i] - w.adn[i];
    const double ft = w.fx[i] * tx + w.fy[i] * ty + w.fz[i] * tz;
    const double k = beta / (alpha + beta) * ft;
    dv[i] = (w.fx[i] - k * tx) / alpha;
    dv[n + i] = (w.fy[i] - k * ty) / alpha;
    dv[2 * n + i] = (w.fz[i] - k * tz) / alpha;
  }
  const double rate = winch_rate(c.time(), x[top_len_][0]);
  dx[top_len_][0] = rate;
  dx[hauled_][0] = -rate * seg_.mu[0];  // mass per length of the top segment into the winch
}

double CableBlock::winch_rate(double t, double top_len) const {
  const double rate = p_.winch.length_rate(t);
  // Hauling stops at the last allowed segment once it is as short as the winch lets it get.
  if (rate < 0.0 && seg_l0_.size() <= static_cast<std::size_t>(p_.winch.minimum_segments) &&
      top_len <= p_.winch.remove_fraction * seg_.nominal[0])
    return 0.0;
  return rate;
}

core::Vec3 CableBlock::water_entry_point(std::span<const double> x, std::span<const double> y,
                                         std::span<const double> z) {
  const std::size_t n = x.size();
  if (z[0] <= 0.0) return {x[0], y[0], z[0]};
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (z[i] > 0.0 && z[i + 1] <= 0.0) {
      const double s = z[i] / (z[i] - z[i + 1]);  // linear interpolation to z = 0
      return {x[i] + s * (x[i + 1] - x[i]), y[i] + s * (y[i + 1] - y[i]), 0.0};
    }
  }
  return {x[n - 1], y[n - 1], z[n - 1]};
}

core::EventResult CableBlock::after_step(const core::StepContext& c, core::StateBuffer& xb) {
  core::EventResult r;
  std::vector<double>& pos = xb[pos_];
  std::vector<double>& vel = xb[vel_];
  double& top_len = xb[top_len_][0];
  double& hauled = xb[hauled_][0];
  std::size_t n = node_count();
  // The top node's true position (the state of a prescribed node is not used).
  core::Vec3 top = p_.top_position_m;
  if (p_.top_end == EndKind::kAttached) top = top_point(c, nullptr, nullptr);
  if (p_.top_end == EndKind::kFree) top = core::Vec3(pos[0], pos[n], pos[2 * n]);
  auto node = [&](std::size_t i) { return core::Vec3(pos[i], pos[n + i], pos[2 * n + i]); };
  auto erase_node = [&](std::vector<double>& a, std::size_t i) {
    for (int k = 2; k >= 0; --k) a.erase(a.begin() + static_cast<long>(k * n + i));
  };
  bool changed = false;
  const auto min_segments = static_cast<std::size_t>(p_.winch.minimum_segments);
  // Hauling: take node 1 into the winch, merge the two top segments.
  // Only the direction the winch turns acts, so a merge is never undone by a split.
  const bool hauling = p_.winch.speed_m_s > 0.0, paying = p_.winch.speed_m_s < 0.0;
  while (hauling && top_len < p_.winch.remove_fraction * seg_.nominal[0] &&
         seg_l0_.size() > min_segments) {
    const core::Vec3 x1 = node(1), x2 = node(2 < n ? 2 : 1);
    const double chord = (x2 - top).norm();
    const double l_new = merged_unstretched_length(chord, (x2 - x1).norm(), seg_l0_[1]);
    // Mass leaving the line: the rest of the top segment, the removed node's point mass, and the
    // change of the lower segment's unstretched length (its momentum goes into the winch).
    hauled += seg_.mu[0] * top_len + seg_.mu[1] * (seg_l0_[1] - l_new) + pm_mass_[1];
    erase_node(pos, 1);
    erase_node(vel, 1);
    for (auto* v : {&seg_l0_, &seg_.ea, &seg_.c_int, &seg_.mu, &seg_.area, &seg_.cdn, &seg_.cdt,
                    &seg_.can, &seg_.cat, &seg_.nominal})
      v->erase(v->begin());
    for (auto* v : {&pm_mass_, &pm_volume_, &pm_cda_, &pm_ca_}) v->erase(v->begin() + 1);
    seg_l0_[0] = l_new;
    top_len = l_new;
    --n;
    changed = true;
  }
  // Paying out: split the top segment, a new node one nominal length above node 1.
  while (paying && top_len > p_.winch.insert_fraction * seg_.nominal[0]) {
    const double nominal = seg_.nominal[0];
    const double s = nominal / top_len;  // share of the top segment below the new node
    const core::Vec3 x1 = node(1);
    const core::Vec3 xn = x1 + s * (top - x1);
    std::vector<double> vnew(3);
    for (int k = 0; k < 3; ++k)
      vnew[static_cast<std::size_t>(k)] =
          vel[static_cast<std::size_t>(k) * n + 1] +
          s * (vel[static_cast<std::size_t>(k) * n] - vel[static_cast<std::size_t>(k) * n + 1]);
    for (int k = 2; k >= 0; --k) {
      pos.insert(pos.begin() + static_cast<long>(k * n + 1), xn[k]);
      vel.insert(vel.begin() + static_cast<long>(k * n + 1), vnew[static_cast<std::size_t>(k)]);
    }
    for (auto* v : {&seg_l0_, &seg_.ea, &seg_.c_int, &seg_.mu, &seg_.area, &seg_.cdn, &seg_.cdt,
                    &seg_.can, &seg_.cat, &seg_.nominal})
      v->insert(v->begin(), v->front());
    for (auto* v : {&pm_mass_, &pm_volume_, &pm_cda_, &pm_ca_}) v->insert(v->begin() + 1, 0.0);
    seg_l0_[1] = nominal;
    seg_l0_[0] = top_len - nominal;
    top_len = seg_l0_[0];
    ++n;
    changed = true;
  }
  if (changed) {
    resize_workspace();
    r.state_changed = true;
  }
  if (p_.winch.speed_m_s > 0.0 && seg_l0_.size() <= min_segments &&
      top_len <= p_.winch.remove_fraction * seg_.nominal[0]) {
    r.stop = true;
    r.message = "the gear is hauled in";
  }
  return r;
}

}  // namespace icesim::gear
