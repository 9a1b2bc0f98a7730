#include "hydro/floe_hydrodynamics.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/errors.hpp"
#include "hydro/prism_below_plane.hpp"
#include "hydro/sea_state.hpp"
#include "hydro/wetted_surface.hpp"

namespace icesim::hydro {

namespace {

void require_non_negative(double v, const char* key) {
  if (!(v >= 0.0) || !std::isfinite(v))
    throw core::InputError(std::string(key) + ": expected a non-negative number, got " +
                           std::to_string(v));
}

core::Quat quat_at(std::span<const double> q, std::size_t i) {
  return core::Quat(q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]).normalized();
}

core::Vec3 vec_at(std::span<const double> v, std::size_t i) {
  return {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
}

}  // namespace

void FloeHydroParams::validate() const {
  require_non_negative(drag_coefficient, "drag_coefficient");
  require_non_negative(vertical_drag_coefficient, "vertical_drag_coefficient");
  require_non_negative(skin_friction_coefficient, "skin_friction_coefficient");
  require_non_negative(panel_size_m, "panel_size");
  added_mass.validate();
}

FloeHydrodynamics::FloeHydrodynamics(const core::WaterKinematics& water, FloeHydroParams params)
    : water_(&water), p_(params) {
  p_.validate();
  sea_ = dynamic_cast<const SeaState*>(&water);
  rho_ = water.water_density();
  g_ = water.gravity();
  vertex_begin_.push_back(0);
  triangle_begin_.push_back(0);
  outline_begin_.push_back(0);
}

std::size_t FloeHydrodynamics::add_floe(const FloeHydroGeometry& g) {
  const bool panel = p_.model == FloeHydroModel::panel;
  const core::TriangleMesh mesh = panel ? refine_mesh(g.mesh, p_.panel_size_m) : g.mesh;
  const double area = std::abs(core::signed_area(g.outline_m));
  if (!(area > 0.0) || !(g.mass_kg > 0.0) || !(g.thickness_m > 0.0))
    throw core::InputError("floe: expected a positive waterplane area, mass and thickness");
  const std::size_t i = mass_.size();
  mass_.push_back(g.mass_kg);
  area_.push_back(area);
  // Archimedes for a prism: rho_w A_wp d = m (capped at the thickness for a sinking floe).
  draught_.push_back(std::min(g.thickness_m, g.mass_kg / (rho_ * area)));
  radius_.push_back(std::sqrt(area / M_PI));  // equivalent disc
  added_mass_.push_back(thin_floe_added_mass(area, draught_.back(), rho_, p_.added_mass));

  // local_plane: the prism's centroidal outline moments and nominal centre of buoyancy (the
  // free-floating one, half the draught above the bottom).
  const core::AreaMoments om = core::area_moments(g.outline_m);
  half_t_.push_back(0.5 * g.thickness_m);
  cob_z_.push_back(-0.5 * g.thickness_m + 0.5 * draught_.back());
  rxx_.push_back(om.iyy_m4 / om.area_m2);  // <x^2> (core::AreaMoments: iyy = integral x^2)
  rxy_.push_back(om.ixy_m4 / om.area_m2);
  ryy_.push_back(om.ixx_m4 / om.area_m2);
  max_outline_ = std::max(max_outline_, g.outline_m.size());
  meshes_.push_back(mesh);
  for (const core::Vec2& o : g.outline_m) {
    ox_.push_back(o.x());
    oy_.push_back(o.y());
  }
  outline_begin_.push_back(ox_.size());
  if (!panel) {
    for (auto* w : {&px_, &py_, &pz_, &peta_, &pex_, &pey_, &pu_, &pv_, &pw_, &pax_, &pay_, &paz_,
                    &pfx_, &pfy_, &pfz_, &pjx_, &pjy_})
      w->resize(mass_.size());
    if (sea_ && p_.waterplane_average) {
      // Equivalent-disc averages per component (see the header): 2 J1(u)/u and 8 J2(u)/u^2.
      for (const double k : sea_->components().k_rad_m) {
        const double u = k * radius_.back();
        const bool small = u < 1e-4;  // series: 1 - u^2/8 and 1 - u^2/12
        area_w_.push_back(small ? 1.0 - u * u / 8.0 : 2.0 * std::cyl_bessel_j(1.0, u) / u);
        slope_w_.push_back(small ? 1.0 - u * u / 12.0 : 8.0 * std::cyl_bessel_j(2.0, u) / (u * u));
      }
    }
    clip_x_.resize(2 * (max_outline_ + 2));
    clip_y_.resize(2 * (max_outline_ + 2));
    vertex_begin_.push_back(0);
    triangle_begin_.push_back(0);
    return i;
  }

  const std::uint32_t base = static_cast<std::uint32_t>(bx_.size());
  for (const core::Vec3& v : mesh.vertices()) {
    bx_.push_back(v.x());
    by_.push_back(v.y());
    bz_.push_back(v.z());
  }
  for (const auto& t : mesh.triangles()) {
    tri_a_.push_back(base + t[0]);
    tri_b_.push_back(base + t[1]);
    tri_c_.push_back(base + t[2]);
  }
  vertex_begin_.push_back(bx_.size());
  triangle_begin_.push_back(tri_a_.size());

  // Workspaces for the largest possible batch.
  const std::size_t nv = bx_.size();
  const std::size_t nq = kMaxPointsPerTriangle * tri_a_.size() + mass_.size();
  for (auto* w : {&gx_, &gy_, &gz_, &eta_}) w->resize(nv);
  for (auto* w :
       {&qx_, &qy_, &qz_, &qwx_, &qwy_, &qwz_, &ku_, &kv_, &kw_, &kax_, &kay_, &kaz_, &kp_})
    w->resize(nq);
  qbegin_.resize(mass_.size() + 1);
  return i;
}

void FloeHydrodynamics::compute(double t, std::span<const double> position,
                                std::span<const double> orientation,
                                std::span<const double> velocity,
                                std::span<const double> angular_velocity,
                                std::span<double> force_body, std::span<double> moment_body) const {
  if (p_.model == FloeHydroModel::local_plane)
    compute_local_plane(t, position, orientation, velocity, angular_velocity, force_body,
                        moment_body);
  else
    compute_panel(t, position, orientation, velocity, angular_velocity, force_body, moment_body);
}

void FloeHydrodynamics::compute_panel(double t, std::span<const double> position,
                                      std::span<const double> orientation,
                                      std::span<const double> velocity,
                                      std::span<const double> angular_velocity,
                                      std::span<double> force_body,
                                      std::span<double> moment_body) const {
  const std::size_t n = size();
  // 1. Panel vertices to the global frame, then one elevation() call for all of them.
  for (std::size_t f = 0; f < n; ++f) {
    const core::Mat3 r = quat_at(orientation, f).toRotationMatrix();
    const core::Vec3 c = vec_at(position, f);
    for (std::size_t v = vertex_begin_[f]; v < vertex_begin_[f + 1]; ++v) {
      const core::Vec3 g = r * core::Vec3(bx_[v], by_[v], bz_[v]) + c;
      gx_[v] = g.x();
      gy_[v] = g.y();
      gz_[v] = g.z();
    }
  }
  const std::size_t nv = vertex_begin_[n];
  water_->elevation(t, std::span<const double>(gx_.data(), nv),
                    std::span<const double>(gy_.data(), nv), std::span<double>(eta_.data(), nv));

  // 2. Clip every panel at the incident surface into quadrature points.
  const QuadratureSink sink{qx_, qy_, qz_, qwx_, qwy_, qwz_};
  std::size_t q = 0;
  for (std::size_t f = 0; f < n; ++f) {
    qbegin_[f] = q;
    for (std::size_t k = triangle_begin_[f]; k < triangle_begin_[f + 1]; ++k) {
      const std::uint32_t a = tri_a_[k], b = tri_b_[k], c = tri_c_[k];
      q += clip_wet_triangle(core::Vec3(gx_[a], gy_[a], gz_[a]), core::Vec3(gx_[b], gy_[b], gz_[b]),
                             core::Vec3(gx_[c], gy_[c], gz_[c]), eta_[a] - gz_[a], eta_[b] - gz_[b],
                             eta_[c] - gz_[c], sink, q);
    }
  }
  qbegin_[n] = q;
  // The floe centres follow the quadrature points in the same kinematics() batch.
  for (std::size_t f = 0; f < n; ++f) {
    qx_[q + f] = position[3 * f];
    qy_[q + f] = position[3 * f + 1];
    qz_[q + f] = position[3 * f + 2];
  }
  const std::size_t nk = q + n;
  const auto in = [nk](const std::vector<double>& v) {
    return std::span<const double>(v.data(), nk);
  };
  const auto out = [nk](std::vector<double>& v) { return std::span<double>(v.data(), nk); };
  water_->kinematics(t, in(qx_), in(qy_), in(qz_), out(ku_), out(kv_), out(kw_), out(kax_),
                     out(kay_), out(kaz_), out(kp_));

  const double rho_g = rho_ * g_;
  const double dyn = p_.froude_krylov ? 1.0 : 0.0;
  for (std::size_t f = 0; f < n; ++f) {
    const core::Quat qf = quat_at(orientation, f);
    const core::Mat3 rt = qf.toRotationMatrix().transpose();  // global -> body
    const core::Vec3 c = vec_at(position, f);
    // 3. Pressure integration, F = -integral of p n dS, p = rho g (-z) + p_dyn (Froude-Krylov;
    // REFERENCES.md sec. 3), moment about the centre of mass.
    core::Vec3 force = core::Vec3::Zero(), moment = core::Vec3::Zero();
    for (std::size_t k = qbegin_[f]; k < qbegin_[f + 1]; ++k) {
      const double p = rho_g * (-qz_[k]) + dyn * kp_[k];
      const core::Vec3 df(-p * qwx_[k], -p * qwy_[k], -p * qwz_[k]);
      force += df;
      moment += core::Vec3(qx_[k] - c.x(), qy_[k] - c.y(), qz_[k] - c.z()).cross(df);
    }
    core::Vec3 fb = rt * force;
    core::Vec3 mb = rt * moment;

    // 4.-5. Diffraction and drag with the kinematics at the centre.
    const std::size_t cq = q + f;
    add_diffraction_and_drag(f, rt, core::Vec3(ku_[cq], kv_[cq], kw_[cq]),
                             core::Vec3(kax_[cq], kay_[cq], kaz_[cq]), velocity, angular_velocity,
                             fb, mb);

    for (int d = 0; d < 3; ++d) {
      force_body[3 * f + d] = fb[d];
      moment_body[3 * f + d] = mb[d];
    }
  }
}

void FloeHydrodynamics::add_diffraction_and_drag(std::size_t f, const core::Mat3& rt,
                                                 const core::Vec3& ub, const core::Vec3& ab,
                                                 std::span<const double> velocity,
                                                 std::span<const double> angular_velocity,
                                                 core::Vec3& fb, core::Vec3& mb) const {
  // Diffraction approximation sum_j A_ij a_j with the undisturbed acceleration at the
  // centre (REFERENCES.md sec. 3; translational terms only, A is diagonal).
  const FloeAddedMass& am = added_mass_[f];
  if (p_.diffraction) {
    const core::Vec3 a_b = rt * ab;
    fb += am.translation_kg.cwiseProduct(a_b);
  }

  // Morison drag with the relative velocity at the centre (REFERENCES.md sec. 3).
  const core::Vec3 vr = rt * ub - vec_at(velocity, f);
  const double uh = std::hypot(vr.x(), vr.y());
  if (uh > 0.0) {
    // Width of the outline across the flow: extent along the horizontal normal to u_r.
    const double nx = -vr.y() / uh, ny = vr.x() / uh;
    double lo = 0.0, hi = 0.0;
    for (std::size_t o = outline_begin_[f]; o < outline_begin_[f + 1]; ++o) {
      const double s = nx * ox_[o] + ny * oy_[o];
      if (o == outline_begin_[f] || s < lo) lo = s;
      if (o == outline_begin_[f] || s > hi) hi = s;
    }
    const double side_area = (hi - lo) * draught_[f];
    const double k_h = 0.5 * rho_ *
                       (p_.drag_coefficient * side_area + p_.skin_friction_coefficient * area_[f]) *
                       uh;
    fb.x() += k_h * vr.x();
    fb.y() += k_h * vr.y();
  }
  fb.z() += 0.5 * rho_ * p_.vertical_drag_coefficient * area_[f] * std::abs(vr.z()) * vr.z();
  const core::Vec3 w = vec_at(angular_velocity, f);
  const double r5 = std::pow(radius_[f], 5);
  const double k_rp = 0.5 * rho_ * p_.vertical_drag_coefficient * (8.0 / 15.0) * r5;
  const double k_y = 0.5 * rho_ * p_.skin_friction_coefficient * (2.0 * M_PI / 5.0) * r5;
  mb.x() -= k_rp * std::abs(w.x()) * w.x();
  mb.y() -= k_rp * std::abs(w.y()) * w.y();
  mb.z() -= k_y * std::abs(w.z()) * w.z();
}

void FloeHydrodynamics::set_active_floes(std::span<const std::uint32_t> ascending_ids) {
  for (std::size_t k = 0; k < ascending_ids.size(); ++k) {
    if (ascending_ids[k] >= size() || (k > 0 && ascending_ids[k] <= ascending_ids[k - 1]))
      throw core::RunError("floe hydrodynamics: active floe ids must ascend and be below " +
                           std::to_string(size()));
  }
  all_active_ = false;
  active_.assign(ascending_ids.begin(), ascending_ids.end());
  active_area_w_.clear();
  active_slope_w_.clear();
  if (area_w_.empty()) return;
  const std::size_t nc = area_w_.size() / size();
  for (const std::uint32_t f : active_) {
    active_area_w_.insert(active_area_w_.end(), area_w_.begin() + f * nc,
                          area_w_.begin() + (f + 1) * nc);
    active_slope_w_.insert(active_slope_w_.end(), slope_w_.begin() + f * nc,
                           slope_w_.begin() + (f + 1) * nc);
  }
}

void FloeHydrodynamics::set_all_floes_active() {
  all_active_ = true;
  active_.clear();
  active_area_w_.clear();
  active_slope_w_.clear();
}

void FloeHydrodynamics::patch_kinematics(double t, std::size_t n) const {
  const auto sp = [n](std::vector<double>& v) { return std::span<double>(v.data(), n); };
  if (sea_) {
    const bool all = all_active_;
    sea_->surface_patch(t, sp(px_), sp(py_), sp(pz_),
                        {sp(peta_), sp(pex_), sp(pey_), sp(pu_), sp(pv_), sp(pw_), sp(pax_),
                         sp(pay_), sp(paz_), sp(pfx_), sp(pfy_), sp(pfz_), sp(pjx_), sp(pjy_),
                         all ? area_w_ : active_area_w_, all ? slope_w_ : active_slope_w_});
    return;
  }
  // Any other water: point queries, slopes and the a_z gradient by central differences over
  // +-0.5 m (second-order accurate; only for WaterKinematics that are not a SeaState).
  constexpr double h = 0.5;
  for (std::size_t f = 0; f < n; ++f) {
    const double x = px_[f], y = py_[f], z = pz_[f];
    const double xs[5] = {x, x + h, x - h, x, x};
    const double ys[5] = {y, y, y, y + h, y - h};
    const double zs[5] = {z, z, z, z, z};
    double e[5], u[5], v[5], w[5], ax[5], ay[5], az[5], p[5];
    water_->elevation(t, xs, ys, e);
    water_->kinematics(t, xs, ys, zs, u, v, w, ax, ay, az, p);
    peta_[f] = e[0];
    pex_[f] = (e[1] - e[2]) / (2.0 * h);
    pey_[f] = (e[3] - e[4]) / (2.0 * h);
    pu_[f] = u[0];
    pv_[f] = v[0];
    pw_[f] = w[0];
    pax_[f] = ax[0];
    pay_[f] = ay[0];
    paz_[f] = az[0];
    pfx_[f] = ax[0];
    pfy_[f] = ay[0];
    pfz_[f] = az[0];
    pjx_[f] = (az[1] - az[2]) / (2.0 * h);
    pjy_[f] = (az[3] - az[4]) / (2.0 * h);
  }
}

void FloeHydrodynamics::compute_local_plane(double t, std::span<const double> position,
                                            std::span<const double> orientation,
                                            std::span<const double> velocity,
                                            std::span<const double> angular_velocity,
                                            std::span<double> force_body,
                                            std::span<double> moment_body) const {
  // Patch point k belongs to floe id_of(k): every floe, or the active ones.
  const std::size_t m = all_active_ ? size() : active_.size();
  const auto id_of = [&](std::size_t k) { return all_active_ ? k : std::size_t{active_[k]}; };
  // 1. One kinematics batch at every floe's nominal centre of buoyancy.
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t f = id_of(k);
    const core::Vec3 b =
        quat_at(orientation, f) * core::Vec3(0.0, 0.0, cob_z_[f]) + vec_at(position, f);
    px_[k] = b.x();
    py_[k] = b.y();
    pz_[k] = b.z();
  }
  patch_kinematics(t, m);

  const bool waves = p_.froude_krylov;
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t f = id_of(k);
    const core::Mat3 r = quat_at(orientation, f).toRotationMatrix();
    const core::Mat3 rt = r.transpose();
    const core::Vec3 c = vec_at(position, f);
    // 2. The prism below the local tangent plane z = eta_c + s . (x - x_B) (calm level plane
    // without wave pressure). Depth below it, s(r_b) = s0 + g . r_b in the body frame.
    const double eta = waves ? peta_[k] : 0.0;
    const double sx = waves ? pex_[k] : 0.0, sy = waves ? pey_[k] : 0.0;
    const double s0 = eta + sx * (c.x() - px_[k]) + sy * (c.y() - py_[k]) - c.z();
    const core::Vec3 g = rt * core::Vec3(sx, sy, -1.0);
    const std::size_t o0 = outline_begin_[f], no = outline_begin_[f + 1] - o0;
    const PrismBelowPlane wet = prism_below_plane(std::span<const double>(ox_.data() + o0, no),
                                                  std::span<const double>(oy_.data() + o0, no),
                                                  half_t_[f], s0, g, clip_x_, clip_y_);
    // 3. Froude-Krylov of a small body in the linear pressure field grad p = -rho (a + g e_z):
    // F = rho V (a + g e_z) (DNV-RP-C205 sec. 6.2.2; Newman 1977 sec. 4.16), acting at r_B.
    const core::Vec3 a = waves ? core::Vec3(pfx_[k], pfy_[k], pfz_[k]) : core::Vec3::Zero();
    const core::Vec3 force = rho_ * wet.volume_m3 * (a + core::Vec3(0.0, 0.0, g_));
    core::Vec3 fb = rt * force;
    core::Vec3 mb = wet.centroid_m.cross(fb);
    if (waves) {
      // The vertical acceleration varies across the waterplane as J . r (body: R^T J), which
      // gives the pitch/roll moment rho integral r x (0, 0, J . r) dV ~ rho V (<y J.r>, -<x J.r>)
      // with the outline's second moments (the depth-decay term of the wave pitch moment).
      const core::Vec3 jb = rt * core::Vec3(pjx_[k], pjy_[k], 0.0);
      const double xj = jb.x() * rxx_[f] + jb.y() * rxy_[f];
      const double yj = jb.x() * rxy_[f] + jb.y() * ryy_[f];
      mb.x() += rho_ * wet.volume_m3 * yj;
      mb.y() -= rho_ * wet.volume_m3 * xj;
    }
    // 4.-5. Diffraction and drag with the kinematics at B.
    add_diffraction_and_drag(f, rt, core::Vec3(pu_[k], pv_[k], pw_[k]),
                             core::Vec3(pax_[k], pay_[k], paz_[k]), velocity, angular_velocity, fb,
                             mb);
    for (int d = 0; d < 3; ++d) {
      force_body[3 * f + d] = fb[d];
      moment_body[3 * f + d] = mb[d];
    }
  }
}

}  // namespace icesim::hydro
