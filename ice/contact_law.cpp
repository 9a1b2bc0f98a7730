#include "ice/contact_law.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/errors.hpp"

namespace icesim::ice {

using core::Vec3;

namespace {

void require(bool ok, const std::string& key, const char* expected, double got) {
  if (!ok) {
    throw core::InputError(key + ": expected " + expected + ", got " + std::to_string(got));
  }
}

// Tangential spring with a Coulomb cap: increments the rotated history by the relative sliding
// displacement and limits |Ft| <= mu |Fn| (Hopkins: Ft(t_p) = Ft(t_{p-1}) - k_ts v_t dt, written
// for A whose tangential velocity relative to B is -v_t).
void tangential(const ContactKinematics& k, const ContactHistoryState& h, double stiffness_n_m,
                double damping_n_s_m, double mu, double fn, ContactForce& out) {
  const Vec3& n = k.normal;
  const Vec3 vt = k.relative_velocity_m_s - n.dot(k.relative_velocity_m_s) * n;
  const Vec3 spring =
      rotate_into_tangent_plane(h.tangential_force_n, n) + stiffness_n_m * vt * k.dt_s;
  Vec3 ft = spring + damping_n_s_m * vt;
  const double limit = mu * fn;
  const double mag = ft.norm();
  Vec3 stored = spring;
  if (mag > limit) {
    ft = mag > 0.0 ? Vec3(ft * (limit / mag)) : Vec3::Zero();
    stored = ft;  // the spring slips: it keeps the Coulomb force
    out.sliding = true;
  }
  out.tangential_force_n = ft;
  out.next.tangential_force_n = stored;
}

}  // namespace

Vec3 rotate_into_tangent_plane(const Vec3& f, const Vec3& normal) {
  const Vec3 t = f - normal.dot(f) * normal;
  const double tn = t.norm();
  if (!(tn > 0.0)) return Vec3::Zero();
  return t * (f.norm() / tn);
}

double no_attraction_restitution(double zeta) {
  if (!(zeta > 0.0)) return 1.0;
  if (zeta >= 1.0) return kMinLinearRestitution;
  const double s = std::sqrt(1.0 - zeta * zeta);
  return std::exp(-(zeta / s) *
                  (std::numbers::pi - std::atan2(2.0 * zeta * s, 1.0 - 2.0 * zeta * zeta)));
}

double damping_ratio_for_restitution(double e) {
  if (e >= 1.0) return 0.0;
  double lo = 0.0, hi = 1.0;  // e(zeta) falls monotonically on [0, 1]
  while (hi - lo > 1e-14) {
    const double mid = 0.5 * (lo + hi);
    (no_attraction_restitution(mid) > e ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

void ViscoelasticPlasticParams::set_restitution(double e) {
  restitution = e;
  damping_ratio = e >= kMinLinearRestitution ? damping_ratio_for_restitution(e) : 1.0;
}

double ViscoelasticPlasticParams::normal_stiffness_for(double area_m2, double share) const {
  const double k = share * normal_stiffness_n_m;
  if (yield_overlap_m > 0.0) {
    const double k_area = compressive_strength_pa * area_m2 / yield_overlap_m;
    return k_area > k ? k_area : k;
  }
  return k;
}

double ViscoelasticPlasticParams::normal_damping_for(double stiffness_n_m, double effective_mass_kg,
                                                     double share) const {
  if (restitution > 0.0) {
    // zeta = c / (2 sqrt(k m_eff)), the same for every pair
    return 2.0 * damping_ratio * std::sqrt(stiffness_n_m * effective_mass_kg * share);
  }
  return share * normal_damping_n_s_m;
}

void ViscoelasticPlasticParams::validate(const std::string& key) const {
  require(normal_stiffness_n_m > 0.0, key + ".normal_stiffness", "a positive number",
          normal_stiffness_n_m);
  require(normal_damping_n_s_m >= 0.0, key + ".normal_damping", "a number >= 0",
          normal_damping_n_s_m);
  require(compressive_strength_pa > 0.0, key + ".compressive_strength", "a positive number",
          compressive_strength_pa);
  require(tangential_stiffness_n_m >= 0.0, key + ".tangential_stiffness", "a number >= 0",
          tangential_stiffness_n_m);
  require(friction >= 0.0, key + ".friction", "a number >= 0", friction);
  require(yield_overlap_m >= 0.0, key + ".yield_overlap", "a number >= 0", yield_overlap_m);
  require(restitution == 0.0 || (restitution >= kMinLinearRestitution && restitution <= 1.0),
          key + ".restitution",
          "a number in [0.1354, 1] (exp(-2), critical damping, is the least a linear dashpot that "
          "never attracts gives)",
          restitution);
  // The dashpot uses damping_ratio whenever restitution is set, so the two must belong together:
  // a restitution assigned without set_restitution() would leave the ratio of another e (or 0, no
  // damping at all) and silently give a different restitution.
  if (restitution > 0.0) {
    ViscoelasticPlasticParams expected;
    expected.set_restitution(restitution);
    const std::string what = "the damping ratio of the restitution " + std::to_string(restitution) +
                             " (" + std::to_string(expected.damping_ratio) +
                             "): set the restitution with set_restitution(), which sets both";
    require(std::abs(damping_ratio - expected.damping_ratio) <= 1e-12, key + ".damping_ratio",
            what.c_str(), damping_ratio);
  }
}

void HertzMindlinParams::validate(const std::string& key) const {
  require(youngs_modulus_a_pa > 0.0, key + ".youngs_modulus[0]", "a positive number",
          youngs_modulus_a_pa);
  require(youngs_modulus_b_pa > 0.0, key + ".youngs_modulus[1]", "a positive number",
          youngs_modulus_b_pa);
  require(poisson_ratio_a > -1.0 && poisson_ratio_a < 0.5, key + ".poisson_ratio[0]",
          "a number in (-1, 0.5)", poisson_ratio_a);
  require(poisson_ratio_b > -1.0 && poisson_ratio_b < 0.5, key + ".poisson_ratio[1]",
          "a number in (-1, 0.5)", poisson_ratio_b);
  require(restitution > 0.0 && restitution <= 1.0, key + ".restitution", "a number in (0, 1]",
          restitution);
  require(friction >= 0.0, key + ".friction", "a number >= 0", friction);
  require(rolling_friction >= 0.0, key + ".rolling_friction", "a number >= 0", rolling_friction);
}

double HertzMindlinParams::effective_youngs_modulus_pa() const {
  // 1/E* = (1 - v_i^2)/E_i + (1 - v_j^2)/E_j (REFERENCES.md 4)
  return 1.0 / ((1.0 - poisson_ratio_a * poisson_ratio_a) / youngs_modulus_a_pa +
                (1.0 - poisson_ratio_b * poisson_ratio_b) / youngs_modulus_b_pa);
}

double HertzMindlinParams::effective_shear_modulus_pa() const {
  // 1/G* = 2(2 - v_i)(1 + v_i)/E_i + 2(2 - v_j)(1 + v_j)/E_j (Mindlin 1949; EDEM theory guide)
  return 1.0 / (2.0 * (2.0 - poisson_ratio_a) * (1.0 + poisson_ratio_a) / youngs_modulus_a_pa +
                2.0 * (2.0 - poisson_ratio_b) * (1.0 + poisson_ratio_b) / youngs_modulus_b_pa);
}

void HystereticLinearParams::validate(const std::string& key) const {
  require(loading_stiffness_n_m > 0.0, key + ".normal_stiffness", "a positive number",
          loading_stiffness_n_m);
  require(restitution > 0.0 && restitution <= 1.0, key + ".restitution", "a number in (0, 1]",
          restitution);
  require(tangential_stiffness_ratio >= 0.0, key + ".tangential_stiffness_ratio", "a number >= 0",
          tangential_stiffness_ratio);
  require(friction >= 0.0, key + ".friction", "a number >= 0", friction);
}

// Elastic-perfectly-plastic normal law: the overlap d splits into an elastic part d - d_p and a
// crushed part d_p that never recovers (the crushed ice is gone). Without the split the cap alone
// would be a reversible nonlinear spring: a floe crushed metres deep (a stem cutting into it)
// would get the whole crushing work s_c A_c d back as kinetic energy on unloading, and in the crab
// scenario such floes were thrown off the bow at 10-20 m/s. With it, the spring never stores more
// than (s_c A_c)^2 / (2 k_ns), and unloading releases only that.
ContactForce ViscoelasticPlasticLaw::evaluate(const ContactKinematics& k,
                                              const ContactHistoryState& h) const {
  ContactForce out;
  out.next = h;
  if (!(k.depth_m > 0.0)) return out;
  const double approach = -k.normal.dot(k.relative_velocity_m_s);
  const double kn = params.normal_stiffness_for(k.area_m2, k.stiffness_share);
  const double cn = params.normal_damping_for(kn, k.effective_mass_kg, k.stiffness_share);
  const double cap = params.compressive_strength_pa * k.area_m2;  // |Fn| <= s_c A_c (Hopkins)
  // Fn = k_ns (d - d_p) - k_nv v_n (Hopkins; v_n the separation rate, = -approach here)
  const double trial = kn * (k.depth_m - h.plastic_overlap_m) + cn * approach;
  // Plastic flow: the crushed part grows until the spring alone is at the cap.
  const double dp = std::max(h.plastic_overlap_m, k.depth_m - cap / kn);
  double fn = kn * (k.depth_m - dp) + cn * approach;
  fn = fn > 0.0 ? fn : 0.0;  // never attractive
  if (trial > cap || fn > cap) {
    fn = std::min(fn, cap);
    out.plastic = true;
  }
  out.next.plastic_overlap_m = dp;
  out.normal_force_n = fn;
  tangential(k, h, k.stiffness_share * params.tangential_stiffness_n_m, 0.0, params.friction, fn,
             out);
  out.force_on_a_n = -fn * k.normal + out.tangential_force_n;
  return out;
}

ContactForce HertzMindlinLaw::evaluate(const ContactKinematics& k,
                                       const ContactHistoryState& h) const {
  ContactForce out;
  out.next = h;
  if (!(k.depth_m > 0.0)) return out;
  const double e_star = params.effective_youngs_modulus_pa();
  const double g_star = params.effective_shear_modulus_pa();
  const double r_star = k.effective_radius_m;
  const double d = k.depth_m;
  const double sqrt_rd = std::sqrt(r_star * d);
  const double ln_e = std::log(params.restitution);
  // beta = ln e / sqrt(ln^2 e + pi^2) (REFERENCES.md 4; EDEM theory guide)
  const double beta = ln_e / std::sqrt(ln_e * ln_e + std::numbers::pi * std::numbers::pi);
  const double s_n = 2.0 * e_star * sqrt_rd;            // S_n = 2 E* sqrt(R* d)
  const double s_t = 8.0 * g_star * sqrt_rd;            // S_t = 8 G* sqrt(R* d)
  const double c = -2.0 * std::sqrt(5.0 / 6.0) * beta;  // >= 0 since beta <= 0
  const double approach = -k.normal.dot(k.relative_velocity_m_s);
  // Fn = (4/3) E* sqrt(R*) d^1.5 plus damping 2 sqrt(5/6) |b| sqrt(S_n m*) v (Hertz; Tsuji 1992)
  double fn = (4.0 / 3.0) * e_star * std::sqrt(r_star) * d * std::sqrt(d) +
              c * std::sqrt(s_n * k.effective_mass_kg) * approach;
  fn = fn > 0.0 ? k.stiffness_share * fn : 0.0;
  out.normal_force_n = fn;
  tangential(k, h, k.stiffness_share * s_t,
             k.stiffness_share * c * std::sqrt(s_t * k.effective_mass_kg), params.friction, fn,
             out);
  out.force_on_a_n = -fn * k.normal + out.tangential_force_n;
  // Rolling friction torque -mu_r Fn R w_unit (REFERENCES.md 4; EDEM rolling friction model)
  const double wn = k.relative_angular_velocity_rad_s.norm();
  if (wn > 0.0 && params.rolling_friction > 0.0) {
    out.torque_on_a_nm =
        -params.rolling_friction * fn * r_star * (k.relative_angular_velocity_rad_s / wn);
  }
  return out;
}

ContactForce HystereticLinearLaw::evaluate(const ContactKinematics& k,
                                           const ContactHistoryState& h) const {
  ContactForce out;
  out.next = h;
  if (!(k.depth_m > 0.0)) {
    out.next.max_depth_m = 0.0;
    return out;
  }
  const double knl = k.stiffness_share * params.loading_stiffness_n_m;
  const double knu = knl / (params.restitution * params.restitution);  // K_nu = K_nl / e^2
  const double d = k.depth_m;
  const double dmax = h.max_depth_m;
  // Walton & Braun (1986): load along K_nl; unload and reload along K_nu from the largest overlap.
  double fn = d >= dmax ? knl * d : knl * dmax - knu * (dmax - d);
  fn = fn > 0.0 ? fn : 0.0;
  out.normal_force_n = fn;
  out.next.max_depth_m = d > dmax ? d : dmax;
  tangential(k, h, params.tangential_stiffness_ratio * knl, 0.0, params.friction, fn, out);
  out.force_on_a_n = -fn * k.normal + out.tangential_force_n;
  return out;
}

double max_normal_stiffness_n_m(const ContactLaw& law, double effective_radius_m,
                                double reference_depth_m, double max_contact_area_m2) {
  struct Visitor {
    double r, d, a;
    double operator()(const ViscoelasticPlasticLaw& l) const {
      return l.params.normal_stiffness_for(a, 1.0);
    }
    double operator()(const HertzMindlinLaw& l) const {
      // dFn/dd = 2 E* sqrt(R* d) = S_n (Hertz)
      return 2.0 * l.params.effective_youngs_modulus_pa() * std::sqrt(r * d);
    }
    double operator()(const HystereticLinearLaw& l) const {
      return l.params.loading_stiffness_n_m / (l.params.restitution * l.params.restitution);
    }
  };
  return std::visit(Visitor{effective_radius_m, reference_depth_m, max_contact_area_m2}, law);
}

}  // namespace icesim::ice
