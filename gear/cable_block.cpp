#include "gear/cable_block.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"
#include "gear/cable_bending.hpp"

namespace icesim::gear {

namespace {
constexpr double kPi = 3.14159265358979323846;

// Drag on a node of submerged share s in the relative water velocity r, along the tangent t:
// Hall & Goupee 2015 eqs. 6-7 on the line (per-node coefficients cdn, cdt), Morison
// (DNV-RP-C205 eq. 6.1) on point masses (cda = 1/2 rho Cd A).
inline void add_drag(double s, double cdn, double cdt, double cda, double rx, double ry, double rz,
                     double tx, double ty, double tz, double& fx, double& fy, double& fz) {
  const double rt = rx * tx + ry * ty + rz * tz;
  const double rtx = rt * tx, rty = rt * ty, rtz = rt * tz;
  const double rnx = rx - rtx, rny = ry - rty, rnz = rz - rtz;
  const double rn = std::sqrt(rnx * rnx + rny * rny + rnz * rnz);
  const double r = std::sqrt(rx * rx + ry * ry + rz * rz);
  const double kn = s * (cdn * rn + cda * r);
  const double kt = s * (cdt * std::abs(rt) + cda * r);
  fx += kn * rnx + kt * rtx;
  fy += kn * rny + kt * rty;
  fz += kn * rnz + kt * rtz;
}
// The internal damping grows from zero over the first kDampingRampStrain of strain, so the
// tension is continuous where a slack segment turns taut (the Kelvin-Voigt force C de/dt
// would jump there; cf. Hunt & Crossley 1975 for the same device in contact). Newton's
// iteration in the IMEX methods needs a continuous right-hand side.
// (Ternaries, not std::fmin / std::fmax: without -ffast-math those are libm calls; the values are
// the same for finite arguments.)
inline double damping_ramp(double e) {
  const double r = e / CableBlock::kDampingRampStrain;
  return r < 1.0 ? r : 1.0;
}
}  // namespace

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
      seg_.ei.push_back(s.bending_stiffness_n_m2);
    }
    if (s.bending_stiffness_n_m2 > 0.0) bending_ = true;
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
    StableStep bend;
    bend.limit_s = std::numeric_limits<double>::infinity();
    if (bending_) {
      // The springs on the same shortest segments (lengths fi l0) as the axial limit.
      std::vector<double> l(n - 1), kbend(n, 0.0);
      for (std::size_t j = 0; j + 1 < n; ++j) l[j] = fi * seg_l0_[j];
      for (std::size_t i = 1; i + 1 < n; ++i)
        kbend[i] = bending_node_stiffness(l[i - 1], l[i], seg_.ei[i - 1], seg_.ei[i]);
      bend = cable_bending_stable_step(m, kbend, l, std::span<const bool>(fb.get(), n));
      if (bend.limit_s < stable_.limit_s) stable_ = bend;
    }

    // The explicit part of the IMEX split keeps weight, buoyancy, fluid inertia, the settling
    // damping (rate c: dt < 2 / c, as above) and the relaxation of the prescribed nodes' states
    // (rate 1 / kTrackTime_s); its stiffness is negligible.
    const double rate = std::max(1.0 / kTrackTime_s, p_.settling_damping_1_s);
    explicit_.limit_s = 2.0 / rate;
    explicit_.reason =
        rate > 1.0 / kTrackTime_s
            ? "settling damping " + std::to_string(rate) + " 1/s: dt < 2/rate"
            : "tracking of the prescribed ends, rate " + std::to_string(rate) + " 1/s: dt < 2/rate";
    // Bending is implicit (see cable_block.hpp): soft enough for a modified Newton iteration in
    // the stage solver when gamma omega_max <= 0.44 x 0.2 s x omega_max <= 0.9 at the largest
    // step the explicit part allows (gamma = 0.4358 dt for ARK3(2)4L[2]SA).
    soft_bending_ = bending_ && bend.omega_max_rad_s * explicit_.limit_s <= 2.0;
  }

  top_len_ = declare_state("top_segment_length", 1, "m");
  nodes_ = declare_state("node_state", kStride * n, "m, m/s", false, true);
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
  // Bending springs of the current interior nodes (after winch events too); node 1's depends on
  // the top length and is refreshed in compute().
  bend_k_.assign(bending_ ? n : 0, 0.0);
  if (bending_)
    for (std::size_t i = 1; i + 1 < n; ++i)
      bend_k_[i] = bending_node_stiffness(seg_l0_[i - 1], seg_l0_[i], seg_.ei[i - 1], seg_.ei[i]);
  w_.key = nullptr;
  for (auto* v : {&wi_.x, &wi_.y, &wi_.z, &wi_.vx, &wi_.vy, &wi_.vz, &wi_.eta, &wi_.u, &wi_.v,
                  &wi_.w, &wi_.ax, &wi_.ay, &wi_.az, &wi_.pd, &wi_.fx, &wi_.fy, &wi_.fz})
    v->assign(n, 0.0);
  for (auto* v : {&wi_.qx, &wi_.qy, &wi_.qz}) v->assign(n - 1, 0.0);
  wi_.eta_t = std::numeric_limits<double>::quiet_NaN();
  // Node properties depend on the top segment's (winch) length only at nodes 0 and 1.
  props_.resize(n);
  for (std::size_t i = 0; i < n; ++i) props_[i] = node_props(i, seg_l0_[0]);
  inv_l0_.resize(n - 1);
  for (std::size_t j = 0; j + 1 < n; ++j) inv_l0_[j] = 1.0 / seg_l0_[j];
  // A fully submerged node's mass-matrix inverse (implicit_derivatives): 1 / alpha and
  // beta / (alpha + beta) with alpha = m + rho (Can V + Ca V_pm), beta = rho (Cat - Can) V.
  wet_inv_alpha_.resize(n);
  wet_kappa_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const NodeProps& np = props_[i];
    const double adn = rho_ * (np.can + pm_ca_[i]), adt = rho_ * (np.cat + pm_ca_[i]);
    const double alpha = np.m + adn, beta = adt - adn;
    wet_inv_alpha_[i] = 1.0 / alpha;
    wet_kappa_[i] = beta / (alpha + beta);
  }
  for (auto* v : {&wj_.al, &wj_.ad, &wj_.au, &wj_.bl, &wj_.bd, &wj_.bu})
    v->assign(n, core::Mat3::Zero());
  wj_.prescribed.assign(n, 0);
  wj_.c.assign(n, core::Vec3::Zero());
  wj_.r.assign(n, core::Vec3::Zero());
  wj_.s.resize(n);
}

void CableBlock::initial_state(core::StateView x) const {
  const std::size_t n = node_count();
  auto st = x[nodes_];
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
    for (int k = 0; k < 3; ++k) {
      st[kStride * i + static_cast<std::size_t>(k)] = r[k];
      st[kStride * i + 3 + static_cast<std::size_t>(k)] = 0.0;
    }
    if (i + 1 < n) s += seg_l0_[i];
  }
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
  const auto st = xs[nodes_];
  if (st.size() != kStride * n) throw core::RunError(name() + ": node state size mismatch");
  Work& w = w_;
  const double t = c.time();
  for (std::size_t i = 0; i < n; ++i) {
    const double* q = st.data() + kStride * i;
    w.x[i] = q[0], w.y[i] = q[1], w.z[i] = q[2], w.vx[i] = q[3], w.vy[i] = q[4], w.vz[i] = q[5];
  }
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
    water_->kinematics_with_elevation(t, w.x, w.y, w.z, w.u, w.v, w.w, w.ax, w.ay, w.az, w.pd,
                                      w.eta);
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
      const double raw = seg_.ea[j] * e + damping_ramp(e) * seg_.c_int[j] * de;
      tension = raw > 0.0 ? raw : 0.0;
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
  if (bending_) {
    if (n > 2) bend_k_[1] = bending_node_stiffness(top_len, seg_l0_[1], seg_.ei[0], seg_.ei[1]);
    energy += add_bending_forces(w.x, w.y, w.z, bend_k_, w.fx, w.fy, w.fz);
  }

  double bed_force = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const NodeProps np = cached_props(i, top_len);
    const double m = np.m, vol = np.vol, cdn = np.cdn, cdt = np.cdt, can = np.can, cat = np.cat,
                 dl = np.dl;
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
      const double s = submerged_share(w.eta[i] - w.z[i], np.d);
      if (s > 0.0) {
        fz += s * rho_ * g_ * vol;  // buoyancy (Archimedes)
        add_drag(s, cdn, cdt, pm_cda_[i], w.u[i] - w.vx[i], w.v[i] - w.vy[i], w.w[i] - w.vz[i], tx,
                 ty, tz, fx, fy, fz);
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
  const core::Vec3 along = water_entry_point(w_.x, w_.y, w_.z);
  y.set(entry_out_,
        p_.water_entry == WaterEntryMethod::kTensionDirection
            ? water_entry_from_direction(core::Vec3(w_.x[0], w_.y[0], w_.z[0]),
                                         core::Vec3(w_.qx[0], w_.qy[0], w_.qz[0]), along)
            : along);
  y.set(mass_out_, w_.mass_total);
  y.set(hauled_out_, x[hauled_][0]);
  y.set(bed_out_, w_.bed_force);
  y.set(energy_out_, w_.energy);
}

void CableBlock::derivatives(const core::StepContext& c, core::ConstStateView x,
                             core::StateView dx) const {
  if (w_.key != x.all().data() || w_.t != c.time()) compute(c, x);
  const std::size_t n = node_count();
  const auto st = x[nodes_];
  auto d = dx[nodes_];
  const Work& w = w_;
  for (std::size_t i = 0; i < n; ++i) {
    double* dq = d.data() + kStride * i;
    const bool prescribed = (i == 0 && p_.top_end != EndKind::kFree) ||
                            (i + 1 == n && p_.bottom_end == EndKind::kFixed);
    if (prescribed) {
      // The node's state follows the prescribed motion (it is what the implicit part sees).
      const double* q = st.data() + kStride * i;
      const double r[6] = {w.x[i], w.y[i], w.z[i], w.vx[i], w.vy[i], w.vz[i]};
      for (int k = 0; k < 3; ++k) {
        dq[k] = r[3 + k] + (r[k] - q[k]) / kTrackTime_s;
        dq[3 + k] = (r[3 + k] - q[3 + k]) / kTrackTime_s;
      }
      continue;
    }
    dq[0] = w.vx[i];
    dq[1] = w.vy[i];
    dq[2] = w.vz[i];
    // Mass matrix m I + a_n (I - t t^T) + a_t t t^T = alpha I + beta t t^T, inverted in closed
    // form (Sherman-Morrison): (1/alpha) (I - beta / (alpha + beta) t t^T).
    const double tx = w.ax[i], ty = w.ay[i], tz = w.az[i];
    const double alpha = w.mass[i] + w.adn[i];
    const double beta = w.adt[i] - w.adn[i];
    const double ft = w.fx[i] * tx + w.fy[i] * ty + w.fz[i] * tz;
    const double k = beta / (alpha + beta) * ft;
    dq[3] = (w.fx[i] - k * tx) / alpha;
    dq[4] = (w.fy[i] - k * ty) / alpha;
    dq[5] = (w.fz[i] - k * tz) / alpha;
  }
  const double rate = winch_rate(c.time(), x[top_len_][0]);
  dx[top_len_][0] = rate;
  dx[hauled_][0] = -rate * seg_.mu[0];  // mass per length of the top segment into the winch
}

CableBlock::NodeProps CableBlock::node_props(std::size_t i, double top_len) const {
  // Tributary halves of the adjacent segments (unstretched): mass, volume, drag, added mass.
  const std::size_t n = node_count();
  NodeProps r{pm_mass_[i], pm_volume_[i], 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  for (int side = 0; side < 2; ++side) {
    if ((side == 0 && i == 0) || (side == 1 && i + 1 == n)) continue;
    const std::size_t j = side == 0 ? i - 1 : i;
    const double hl = 0.5 * (j == 0 ? top_len : seg_l0_[j]);
    r.m += seg_.mu[j] * hl;
    const double v = seg_.area[j] * hl;
    r.vol += v;
    r.cdn += seg_.cdn[j] * hl;
    r.cdt += seg_.cdt[j] * hl;
    r.can += seg_.can[j] * v;
    r.cat += seg_.cat[j] * v;
    r.dl += std::sqrt(seg_.area[j] * 4.0 / kPi) * hl;  // contact patch: diameter x length
  }
  r.d = std::sqrt(4.0 * seg_.area[std::min(i, n - 2)] / kPi);
  return r;
}

double CableBlock::submerged_share(double depth, double d) const {
  // Submerged share of the node: linear over one diameter around the local surface.
  return d > 0 ? std::clamp(depth / d + 0.5, 0.0, 1.0) : (depth > 0 ? 1.0 : 0.0);
}

void CableBlock::load_implicit_nodes(double t, core::ConstStateView xs) const {
  const std::size_t n = node_count();
  const auto st = xs[nodes_];
  if (st.size() != kStride * n) throw core::RunError(name() + ": node state size mismatch");
  ImplicitWork& w = wi_;
  for (std::size_t i = 0; i < n; ++i) {
    const double* q = st.data() + kStride * i;
    w.x[i] = q[0], w.y[i] = q[1], w.z[i] = q[2], w.vx[i] = q[3], w.vy[i] = q[4], w.vz[i] = q[5];
  }
  // The water (elevation for the submerged share, velocity for the drag) is evaluated once per
  // time at the first positions seen: within one stage the Newton iterates move the nodes by
  // far less than the waves' length scales, and every call at that time sees the same values,
  // so the explicit part (derivatives() minus this) and ARKODE's implicit stage values agree.
  if (water_ && w.eta_t != t) {
    water_->kinematics_with_elevation(t, w.x, w.y, w.z, w.u, w.v, w.w, w.ax, w.ay, w.az, w.pd,
                                      w.eta);
    w.eta_t = t;
  }
}

void CableBlock::implicit_derivatives(double t, core::ConstStateView xs, core::StateView dx) const {
  // The stiff part of derivatives(): dx/dt = v, and the axial tension, bending, seabed contact and
  // drag through the same mass matrix, from the cable's own states (the prescribed nodes' states
  // track the prescribed motion). Everything else is left to the explicit part.
  // The hot path of the IMEX methods (every Newton iteration and every explicit stage): one pass
  // over the segments writing each node's net tension force, reciprocals instead of divisions,
  // the mass matrix's inverse of a fully submerged node precomputed (resize_workspace).
  const std::size_t n = node_count();
  auto d = dx.all();
  load_implicit_nodes(t, xs);
  ImplicitWork& w = wi_;
  const double top_len = xs[top_len_][0];
  const double top_rate = winch_rate(t, top_len);
  // Axial tension, as in compute() (Hall & Goupee 2015 eqs. 2-3); node j's force is
  // T_j q_j - T_{j-1} q_{j-1}.
  double pfx = 0.0, pfy = 0.0, pfz = 0.0;  // the previous segment's T q
  constexpr double inv_ramp = 1.0 / kDampingRampStrain;
  for (std::size_t j = 0; j + 1 < n; ++j) {
    const double il0 = j == 0 ? 1.0 / top_len : inv_l0_[j];
    const double ddx = w.x[j + 1] - w.x[j], ddy = w.y[j + 1] - w.y[j], ddz = w.z[j + 1] - w.z[j];
    const double l = std::sqrt(ddx * ddx + ddy * ddy + ddz * ddz);
    const double inv = l > 0 ? 1.0 / l : 0.0;
    const double qx = ddx * inv, qy = ddy * inv, qz = ddz * inv;
    const double e = l * il0 - 1.0;
    double tension = 0.0;
    if (e > 0.0) {
      const double de = (qx * (w.vx[j + 1] - w.vx[j]) + qy * (w.vy[j + 1] - w.vy[j]) +
                         qz * (w.vz[j + 1] - w.vz[j])) *
                            il0 -
                        (j == 0 ? l * il0 * il0 * top_rate : 0.0);
      const double r = e < kDampingRampStrain ? e * inv_ramp : 1.0;  // damping_ramp
      const double raw = seg_.ea[j] * e + r * seg_.c_int[j] * de;
      tension = raw > 0.0 ? raw : 0.0;
    }
    w.qx[j] = qx, w.qy[j] = qy, w.qz[j] = qz;
    const double tfx = tension * qx, tfy = tension * qy, tfz = tension * qz;
    w.fx[j] = tfx - pfx, w.fy[j] = tfy - pfy, w.fz[j] = tfz - pfz;
    pfx = tfx, pfy = tfy, pfz = tfz;
  }
  w.fx[n - 1] = -pfx, w.fy[n - 1] = -pfy, w.fz[n - 1] = -pfz;
  if (bending_) {  // as in compute(), on the states of the prescribed nodes
    if (n > 2) bend_k_[1] = bending_node_stiffness(top_len, seg_l0_[1], seg_.ei[0], seg_.ei[1]);
    add_bending_forces(w.x, w.y, w.z, bend_k_, w.fx, w.fy, w.fz);
  }
  d.front() = 0.0;  // top length and hauled mass: no implicit part
  d.back() = 0.0;
  const bool top_prescribed = p_.top_end != EndKind::kFree;
  const bool bottom_prescribed = p_.bottom_end == EndKind::kFixed;
  NodeProps top_props[2];  // nodes 0 and 1 depend on the top length
  for (std::size_t i = 0; i < std::min<std::size_t>(2, n); ++i)
    top_props[i] = node_props(i, top_len);
  for (std::size_t i = 0; i < n; ++i) {
    double* dq = d.data() + position_index(i, 0);
    if ((i == 0 && top_prescribed) || (i + 1 == n && bottom_prescribed)) {
      for (std::size_t k = 0; k < kStride; ++k) dq[k] = 0.0;
      continue;
    }
    const NodeProps& np = i < 2 ? top_props[i] : props_[i];
    double fx = w.fx[i], fy = w.fy[i], fz = w.fz[i];
    if (bed_) {
      const SeabedForce b =
          seabed_force(p_.seabed, bed_z_, np.dl, w.z[i], w.vx[i], w.vy[i], w.vz[i]);
      fx += b.fx, fy += b.fy, fz += b.fz;
    }
    double tx, ty, tz;  // the node's tangent, as in compute()
    if (i == 0) {
      tx = w.qx[0], ty = w.qy[0], tz = w.qz[0];
    } else if (i + 1 == n) {
      tx = w.qx[n - 2], ty = w.qy[n - 2], tz = w.qz[n - 2];
    } else {
      tx = w.qx[i - 1] + w.qx[i], ty = w.qy[i - 1] + w.qy[i], tz = w.qz[i - 1] + w.qz[i];
      const double tn = std::sqrt(tx * tx + ty * ty + tz * tz);
      if (tn > 0) {
        const double itn = 1.0 / tn;
        tx *= itn, ty *= itn, tz *= itn;
      }
    }
    // The same Sherman-Morrison inverse of m I + a_n (I - t t^T) + a_t t t^T as derivatives():
    // (1/alpha) (I - beta / (alpha + beta) t t^T), alpha = m + a_n, beta = a_t - a_n.
    double inv_alpha = 1.0 / np.m, kappa = 0.0;  // kappa = beta / (alpha + beta)
    if (water_) {
      const double s = submerged_share(w.eta[i] - w.z[i], np.d);
      if (s > 0.0) {
        add_drag(s, np.cdn, np.cdt, pm_cda_[i], w.u[i] - w.vx[i], w.v[i] - w.vy[i],
                 w.w[i] - w.vz[i], tx, ty, tz, fx, fy, fz);
        if (s == 1.0 && i >= 2) {
          inv_alpha = wet_inv_alpha_[i], kappa = wet_kappa_[i];
        } else {
          const double adn = s * rho_ * (np.can + pm_ca_[i]);
          const double adt = s * rho_ * (np.cat + pm_ca_[i]);
          const double alpha = np.m + adn, beta = adt - adn;
          inv_alpha = 1.0 / alpha, kappa = beta / (alpha + beta);
        }
      }
    }
    const double k = kappa * (fx * tx + fy * ty + fz * tz);
    dq[0] = w.vx[i];
    dq[1] = w.vy[i];
    dq[2] = w.vz[i];
    dq[3] = (fx - k * tx) * inv_alpha;
    dq[4] = (fy - k * ty) * inv_alpha;
    dq[5] = (fz - k * tz) * inv_alpha;
  }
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

core::Vec3 CableBlock::water_entry_from_direction(const core::Vec3& top, const core::Vec3& q,
                                                  const core::Vec3& fallback) {
  if (top.z() <= 0.0 || q.z() >= 0.0) return fallback;
  const double s = -top.z() / q.z();  // top + s q has z = 0
  return {top.x() + s * q.x(), top.y() + s * q.y(), 0.0};
}

core::EventResult CableBlock::after_step(const core::StepContext& c, core::StateBuffer& xb) {
  core::EventResult r;
  std::vector<double>& st = xb[nodes_];
  double& top_len = xb[top_len_][0];
  double& hauled = xb[hauled_][0];
  std::size_t n = node_count();
  // The top node's true position (the state of a prescribed node is not used).
  core::Vec3 top = p_.top_position_m;
  if (p_.top_end == EndKind::kAttached) top = top_point(c, nullptr, nullptr);
  auto node = [&](std::size_t i) {
    return core::Vec3(st[kStride * i], st[kStride * i + 1], st[kStride * i + 2]);
  };
  if (p_.top_end == EndKind::kFree) top = node(0);
  auto erase_node = [&](std::size_t i) {
    st.erase(st.begin() + static_cast<long>(kStride * i),
             st.begin() + static_cast<long>(kStride * (i + 1)));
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
    erase_node(1);
    for (auto* v : {&seg_l0_, &seg_.ea, &seg_.c_int, &seg_.mu, &seg_.area, &seg_.cdn, &seg_.cdt,
                    &seg_.can, &seg_.cat, &seg_.nominal, &seg_.ei})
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
    double q[kStride];
    for (std::size_t k = 0; k < 3; ++k) {
      q[k] = xn[static_cast<long>(k)];
      q[3 + k] = st[kStride + 3 + k] + s * (st[3 + k] - st[kStride + 3 + k]);
    }
    st.insert(st.begin() + static_cast<long>(kStride), q, q + kStride);
    for (auto* v : {&seg_l0_, &seg_.ea, &seg_.c_int, &seg_.mu, &seg_.area, &seg_.cdn, &seg_.cdt,
                    &seg_.can, &seg_.cat, &seg_.nominal, &seg_.ei})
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
