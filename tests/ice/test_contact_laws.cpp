// Contact laws: head-on restitution against the analytic linear spring-dashpot result, momentum,
// the plastic cap, stick/slip, history safety under trial evaluations, Hertz force-depth law,
// hysteretic restitution, and the stable step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/errors.hpp"
#include "ice/contact_history.hpp"
#include "ice/contact_kinematics.hpp"
#include "ice/contact_law.hpp"
#include "ice/stable_step.hpp"

namespace icesim::ice {
namespace {

using core::Vec3;
constexpr double kPi = std::numbers::pi;

struct Collision {
  double restitution;
  double momentum_error;  // |p_end - p_start| / (m1 |v1| + m2 |v2|) at the start
  int steps;
};

// Two bodies on the x axis, A at x1 moving +x, B at x2 moving -x, in contact while x1 + gap > x2.
// Classical RK4 with the law evaluated at each trial stage from the committed history; the history
// is committed once per accepted step with the end-of-step state.
Collision collide(const ContactLaw& law, double m1, double m2, double v1, double v2, double dt) {
  const double meff = m1 * m2 / (m1 + m2);
  double x1 = 0.0, x2 = 1.0 + 1e-9;  // surfaces at x1 + 0.5 and x2 - 0.5: start just apart
  ContactHistoryState h;
  const double p0 = m1 * v1 + m2 * v2;
  const double v1_0 = v1, v2_0 = v2;
  const double vrel0 = v2 - v1;
  const auto force_on_a = [&](double ax1, double ax2, double av1, double av2, double tau) {
    ContactKinematics k;
    k.depth_m = (ax1 + 0.5) - (ax2 - 0.5);
    k.area_m2 = 1e9;  // no plastic cap here
    k.normal = Vec3::UnitX();
    k.relative_velocity_m_s = Vec3(av2 - av1, 0, 0);
    k.effective_mass_kg = meff;
    k.effective_radius_m = 0.5;
    k.dt_s = tau;
    return evaluate_contact(law, k, h);
  };
  int steps = 0;
  bool touched = false;
  for (; steps < 10000000; ++steps) {
    // RK4 stages on (x1, x2, v1, v2).
    const auto acc = [&](double a1, double a2, double b1, double b2, double tau) {
      const double f = force_on_a(a1, a2, b1, b2, tau).force_on_a_n.x();
      return std::pair<double, double>(f / m1, -f / m2);
    };
    const auto [a1k1, a2k1] = acc(x1, x2, v1, v2, 0.0);
    const auto [a1k2, a2k2] = acc(x1 + 0.5 * dt * v1, x2 + 0.5 * dt * v2, v1 + 0.5 * dt * a1k1,
                                  v2 + 0.5 * dt * a2k1, 0.5 * dt);
    const auto [a1k3, a2k3] =
        acc(x1 + 0.5 * dt * (v1 + 0.5 * dt * a1k1), x2 + 0.5 * dt * (v2 + 0.5 * dt * a2k1),
            v1 + 0.5 * dt * a1k2, v2 + 0.5 * dt * a2k2, 0.5 * dt);
    const auto [a1k4, a2k4] =
        acc(x1 + dt * (v1 + 0.5 * dt * a1k2), x2 + dt * (v2 + 0.5 * dt * a2k2), v1 + dt * a1k3,
            v2 + dt * a2k3, dt);
    x1 += dt * (v1 + dt * (a1k1 + a1k2 + a1k3) / 6.0);
    x2 += dt * (v2 + dt * (a2k1 + a2k2 + a2k3) / 6.0);
    v1 += dt * (a1k1 + 2 * a1k2 + 2 * a1k3 + a1k4) / 6.0;
    v2 += dt * (a2k1 + 2 * a2k2 + 2 * a2k3 + a2k4) / 6.0;
    commit_history(h, force_on_a(x1, x2, v1, v2, dt));
    const double depth = (x1 + 0.5) - (x2 - 0.5);
    touched = touched || depth > 0.0;
    if (touched && depth < 0.0) break;
  }
  const double p1 = m1 * v1 + m2 * v2;
  return {(v2 - v1) / -vrel0, std::abs(p1 - p0) / (m1 * std::abs(v1_0) + m2 * std::abs(v2_0)),
          steps};
}

// Restitution of a linear spring-dashpot whose force is not allowed to become attractive: the
// contact ends when k d + c d' = 0, before the overlap closes (Schwager & Poeschel 2007, Phys.
// Rev. E 75:051304 / Granular Matter 9:465, eq. for the "no-attraction" case):
//   e = exp(-(zeta/sqrt(1-zeta^2)) (pi - atan(2 zeta sqrt(1-zeta^2) / (1 - 2 zeta^2))))
// The classical e = exp(-zeta pi / sqrt(1-zeta^2)) counts the tensile end of the contact too.
double restitution_no_tension(double zeta) {
  const double s = std::sqrt(1.0 - zeta * zeta);
  return std::exp(-(zeta / s) * (kPi - std::atan(2.0 * zeta * s / (1.0 - 2.0 * zeta * zeta))));
}
double restitution_classical(double zeta) {
  return std::exp(-zeta * kPi / std::sqrt(1.0 - zeta * zeta));
}

TEST(ViscoelasticPlastic, HeadOnRestitutionMatchesAnalyticLinearSpringDashpot) {
  const double m1 = 1000.0, m2 = 3000.0, meff = m1 * m2 / (m1 + m2), k = 1e6;
  const double t_contact = kPi / std::sqrt(k / meff);
  for (double zeta : {0.02, 0.1, 0.3}) {
    ViscoelasticPlasticLaw law;
    law.params.normal_stiffness_n_m = k;
    law.params.normal_damping_n_s_m = zeta * 2.0 * std::sqrt(k * meff);  // zeta = c/(2 sqrt(k m))
    law.params.compressive_strength_pa = 1e9;
    law.params.validate();
    const Collision c = collide(law, m1, m2, 1.0, -0.5, t_contact / 20000.0);
    const double e_exact = restitution_no_tension(zeta);
    // RK4 is 4th order in smooth phases; the force switches on and off inside a step, which leaves
    // an O(dt) error of ~ (dt / t_contact) ~ 5e-5 in e: 1e-4 is the justified band.
    EXPECT_NEAR(c.restitution, e_exact, 1e-4) << "zeta " << zeta;
    // The classical value differs by the tensile tail, which the law excludes (never attractive).
    EXPECT_LT(std::abs(c.restitution - restitution_classical(zeta)),
              std::abs(e_exact - restitution_classical(zeta)) + 1e-4);
    // Forces are equal and opposite: total momentum is conserved to round-off over ~20000 steps.
    EXPECT_LT(c.momentum_error, 1e-12) << "zeta " << zeta;
    std::printf(
        "[ measured ] zeta %.2f: e_sim %.6f, e_no_tension %.6f, e_classical %.6f, "
        "|dp|/p %.2g\n",
        zeta, c.restitution, e_exact, restitution_classical(zeta), c.momentum_error);
  }
}

// With a restitution instead of one fixed dashpot, every pair gets the damping ratio whose
// no-attraction restitution is e: a head-on impact returns e for light and heavy pairs alike
// (effective masses 750 kg and 9.1e5 kg, 1200x apart). Same RK4 band as above.
TEST(ViscoelasticPlastic, RestitutionIsTheSameForLightAndHeavyPairs) {
  for (double e : {0.2, 0.4, 0.8}) {
    ViscoelasticPlasticLaw law;
    law.params.normal_stiffness_n_m = 1e6;
    law.params.compressive_strength_pa = 1e9;
    law.params.set_restitution(e);
    law.params.validate();
    EXPECT_NEAR(no_attraction_restitution(law.params.damping_ratio), e, 1e-12);
    for (const auto& [m1, m2] : {std::pair{1000.0, 3000.0}, std::pair{1e6, 1e7}}) {
      const double meff = m1 * m2 / (m1 + m2);
      const double t_contact = kPi / std::sqrt(1e6 / meff);
      const Collision c = collide(law, m1, m2, 1.0, -0.5, t_contact / 20000.0);
      EXPECT_NEAR(c.restitution, e, 1e-4) << "e " << e << ", m_eff " << meff;
      EXPECT_LT(c.momentum_error, 1e-12);
      std::printf("[ measured ] e %.2f, m_eff %.3g kg: e_sim %.6f\n", e, meff, c.restitution);
    }
  }
  // A fixed dashpot tuned to e = 0.4 for the light pair leaves the heavy pair nearly elastic.
  ViscoelasticPlasticLaw fixed;
  fixed.params.normal_stiffness_n_m = 1e6;
  fixed.params.compressive_strength_pa = 1e9;
  fixed.params.normal_damping_n_s_m =
      2.0 * damping_ratio_for_restitution(0.4) * std::sqrt(1e6 * 750.0);
  const double heavy_meff = 1e6 * 1e7 / 1.1e7;
  const Collision heavy =
      collide(fixed, 1e6, 1e7, 1.0, -0.5, kPi / std::sqrt(1e6 / heavy_meff) / 20000.0);
  EXPECT_GT(heavy.restitution, 0.95);
}

// A heavy floe held at the plastic cap against a wall and then let go (the crab sweep's thrown
// floes, docs/contact.md): it leaves with the speed of a damped oscillator released from rest at
// the elastic overlap x0 = cap / k, which for a given damping ratio is a fixed fraction of
// x0 sqrt(k / m). Exact: x = x0 e^{-zeta w t} (cos w_d t + zeta / sqrt(1 - zeta^2) sin w_d t); the
// contact ends at the first t with k x + c x' = 0 (no attraction). With a fixed dashpot the
// heavier floe would keep more of the stored energy; with a restitution both keep the same share.
TEST(ViscoelasticPlastic, ReleaseFromTheCapReturnsAFixedShareOfTheStoredEnergyPerRestitution) {
  const double k = 1e7, sc = 2e6, area = 20.0, cap = sc * area, x0 = cap / k;  // 4 m (a 20 m face)
  ViscoelasticPlasticLaw law;
  law.params.normal_stiffness_n_m = k;
  law.params.compressive_strength_pa = sc;
  law.params.set_restitution(0.4);
  const double zeta = law.params.damping_ratio;
  // Exact release speed, in units of x0 w_n: bisection on g(t) = x + (2 zeta / w_n) x' (w_n = 1).
  const double wd = std::sqrt(1.0 - zeta * zeta);
  const auto x = [&](double t) {
    return std::exp(-zeta * t) * (std::cos(wd * t) + zeta / wd * std::sin(wd * t));
  };
  const auto xdot = [&](double t) { return -std::exp(-zeta * t) / wd * std::sin(wd * t); };
  double lo = 1e-9, hi = kPi / wd;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (x(mid) + 2.0 * zeta * xdot(mid) > 0.0 ? lo : hi) = mid;
  }
  const double exact_share = xdot(lo) * xdot(lo);  // m v^2 / (k x0^2)
  for (double m : {3.0e4, 2.8e5}) {                // a 10 m and a 20 m floe
    // RK4 from rest at the elastic overlap, past the cap: the history says d_p = d - x0.
    ContactHistoryState h;
    const double d_total = 6.0;
    h.plastic_overlap_m = d_total - x0;
    const double dt = 2.0 * kPi / std::sqrt(k / m) / 20000.0;
    double d = d_total, v = 0.0;  // v: rate of growth of the overlap
    const auto acc = [&](double dd, double vv) {
      ContactKinematics kin;
      kin.depth_m = dd;
      kin.area_m2 = area;
      kin.relative_velocity_m_s = Vec3(-vv, 0, 0);  // approach = -n.(v_B - v_A) = vv
      kin.effective_mass_kg = m;
      return -law.evaluate(kin, h).normal_force_n / m;
    };
    for (int i = 0; i < 100000 && d > h.plastic_overlap_m; ++i) {
      const double a1 = acc(d, v);
      if (i > 0 && a1 == 0.0) break;  // released
      const double a2 = acc(d + 0.5 * dt * v, v + 0.5 * dt * a1);
      const double a3 = acc(d + 0.5 * dt * (v + 0.5 * dt * a1), v + 0.5 * dt * a2);
      const double a4 = acc(d + dt * (v + 0.5 * dt * a2), v + dt * a3);
      d += dt * (v + dt * (a1 + a2 + a3) / 6.0);
      v += dt * (a1 + 2.0 * a2 + 2.0 * a3 + a4) / 6.0;
    }
    const double share = m * v * v / (k * x0 * x0);
    // The release instant falls inside a step: an O(dt / period) = 5e-5 error in the share.
    EXPECT_NEAR(share, exact_share, 1e-3) << "m " << m;
    std::printf("[ measured ] m %.3g kg: released at %.3f m/s, energy share %.5f (exact %.5f)\n", m,
                -v, share, exact_share);
  }
  EXPECT_LT(exact_share, 0.5);  // e = 0.4 dissipates more than half of the stored energy
}

TEST(ViscoelasticPlastic, UndampedContactIsElastic) {
  ViscoelasticPlasticLaw law;
  law.params.normal_damping_n_s_m = 0.0;
  law.params.compressive_strength_pa = 1e9;
  const Collision c = collide(law, 500.0, 500.0, 0.7, 0.0, 1e-5);
  EXPECT_NEAR(c.restitution, 1.0, 1e-4);
}

TEST(ViscoelasticPlastic, SlowCrushingIsCappedAtStrengthTimesArea) {
  ViscoelasticPlasticLaw law;
  law.params.normal_stiffness_n_m = 1e8;
  law.params.normal_damping_n_s_m = 1e5;
  law.params.compressive_strength_pa = 1.5e6;
  ContactHistoryState h;
  int capped = 0;
  for (int i = 1; i <= 200; ++i) {
    ContactKinematics k;
    k.depth_m = 1e-4 * i;                         // crushing at 1 mm/s, dt = 0.1 s
    k.area_m2 = 0.4 * k.depth_m;                  // a wedge edge: the area grows with depth
    k.relative_velocity_m_s = Vec3(-1e-3, 0, 0);  // approaching along the normal +x
    k.dt_s = 0.1;
    const ContactForce f = law.evaluate(k, h);
    const double elastic = 1e8 * k.depth_m + 1e5 * 1e-3;
    const double cap = 1.5e6 * k.area_m2;
    EXPECT_DOUBLE_EQ(f.normal_force_n, std::min(elastic, cap));
    EXPECT_EQ(f.plastic, elastic > cap);
    EXPECT_NEAR(f.force_on_a_n.x(), -f.normal_force_n, 1e-9);
    capped += f.plastic;
    commit_history(h, f);
  }
  EXPECT_GT(capped, 150);  // elastic 1e8 d beats 6e5 d as soon as d > 0: slow crushing is plastic
}

// Crushed ice does not spring back: load 20 cm past the plastic limit at a constant area, then
// unload. The force falls to zero once the overlap has receded by the elastic part cap / k_ns
// (plus the damping term), and the work given back on unloading is the elastic energy
// cap^2 / (2 k_ns) to within the last step's discretisation (one step of travel at the cap).
// Before the plastic split the law returned the whole crushing work, cap x 20 cm.
TEST(ViscoelasticPlastic, CrushedOverlapDoesNotSpringBack) {
  ViscoelasticPlasticLaw law;
  law.params.normal_stiffness_n_m = 1e7;
  law.params.normal_damping_n_s_m = 0.0;
  law.params.compressive_strength_pa = 2e6;
  const double area = 0.5, cap = 2e6 * area, elastic = cap / 1e7;  // 10 cm elastic overlap
  ContactHistoryState h;
  ContactKinematics k;
  k.area_m2 = area;
  k.dt_s = 0.01;
  const double step = 1e-3;  // m per evaluation
  double d = 0.0, crushing_work = 0.0;
  for (int i = 0; i < 300; ++i) {  // load to 30 cm
    d += step;
    k.depth_m = d;
    k.relative_velocity_m_s = Vec3(-0.1, 0, 0);
    const ContactForce f = law.evaluate(k, h);
    EXPECT_LE(f.normal_force_n, cap * (1 + 1e-12));
    crushing_work += f.normal_force_n * step;
    commit_history(h, f);
  }
  EXPECT_NEAR(h.plastic_overlap_m, 0.3 - elastic, 1e-12);
  double returned = 0.0, zero_at = -1.0;
  while (d > 0.0) {
    d -= step;
    k.depth_m = d;
    k.relative_velocity_m_s = Vec3(0.1, 0, 0);
    const ContactForce f = law.evaluate(k, h);
    returned += f.normal_force_n * step;
    if (f.normal_force_n == 0.0 && zero_at < 0.0) zero_at = d;
    commit_history(h, f);
  }
  EXPECT_NEAR(zero_at, 0.3 - elastic, step * 1.01);
  EXPECT_NEAR(returned, cap * elastic / 2.0, cap * step);
  EXPECT_GT(crushing_work, 2.0 * cap * 0.2 * 0.99 / 2.0);  // the crushing work is dissipated
}

// A floe driven into a rigid wall far past the plastic limit (area 0.1 m^2: cap 0.2 MN against
// a 45 t floe at 3 m/s) rebounds with at most the elastic energy cap^2 / (2 k_ns) = 2 kJ
// (RK4 at 1 ms; the bound has a 5 % margin for the discrete unloading), not its 203 kJ.
TEST(ViscoelasticPlastic, DeepCrushingAgainstAWallGivesBackOnlyTheElasticEnergy) {
  ViscoelasticPlasticLaw law;
  law.params.normal_stiffness_n_m = 1e7;
  law.params.normal_damping_n_s_m = 0.0;
  law.params.compressive_strength_pa = 2e6;
  const double m = 45000.0, cap = 2e6 * 0.1, dt = 1e-3;
  double x = 0.0, v = 3.0;  // wall at x = 0, floe face at x, moving +x into it
  ContactHistoryState h;
  const auto force = [&](double xx, double vv, double tau) {
    ContactKinematics k;
    k.depth_m = xx;
    k.area_m2 = 0.1;
    k.normal = Vec3::UnitX();                   // from A (the floe) to B (the wall)
    k.relative_velocity_m_s = Vec3(-vv, 0, 0);  // the wall relative to the floe
    k.effective_mass_kg = m;
    k.dt_s = tau;
    return law.evaluate(k, h);
  };
  double max_depth = 0.0;
  for (int i = 0; i < 200000 && (x > 0.0 || v > 0.0); ++i) {
    const auto acc = [&](double xx, double vv, double tau) {
      return force(xx, vv, tau).force_on_a_n.x() / m;
    };
    const double a1 = acc(x, v, 0.0);
    const double a2 = acc(x + 0.5 * dt * v, v + 0.5 * dt * a1, 0.5 * dt);
    const double a3 = acc(x + 0.5 * dt * (v + 0.5 * dt * a1), v + 0.5 * dt * a2, 0.5 * dt);
    const double a4 = acc(x + dt * (v + 0.5 * dt * a2), v + dt * a3, dt);
    const double xn = x + dt * (v + dt * (a1 + a2 + a3) / 6.0);
    const double vn = v + dt * (a1 + 2.0 * a2 + 2.0 * a3 + a4) / 6.0;
    x = xn;
    v = vn;
    commit_history(h, force(x, v, dt));
    max_depth = std::max(max_depth, x);
  }
  EXPECT_NEAR(max_depth, 0.5 * m * 9.0 / cap, 0.05);  // crushed about KE / cap = 1 m deep
  EXPECT_LT(0.5 * m * v * v, 1.05 * cap * cap / (2.0 * 1e7));
  EXPECT_LT(v, 0.0);  // it did come off the wall
}

// With a yield overlap d_y the spring is max(k_ns, s_c A_c / d_y): crushing starts after d_y of
// elastic overlap for a 1 m^2 and a 20 m^2 face alike (without it: 0.2 m and 4 m at k_ns = 1e7),
// and what unloading gives back is cap d_y / 2 (1 MJ for the 20 m^2 face instead of 80 MJ).
TEST(ViscoelasticPlastic, YieldOverlapBoundsTheElasticRangeForAnyArea) {
  const double dy = 0.05, sc = 2e6, step = 1e-3;
  for (double area : {1.0, 20.0}) {
    ViscoelasticPlasticLaw law;
    law.params.normal_stiffness_n_m = 1e7;
    law.params.normal_damping_n_s_m = 0.0;
    law.params.compressive_strength_pa = sc;
    law.params.yield_overlap_m = dy;
    law.params.validate();
    const double cap = sc * area, k = cap / dy;  // 4e7 and 8e8 N/m, both above k_ns
    ContactHistoryState h;
    ContactKinematics kin;
    kin.area_m2 = area;
    kin.dt_s = 0.01;
    double d = 0.0, first_plastic = -1.0;
    for (int i = 0; i < 200; ++i) {  // load to 20 cm
      d += step;
      kin.depth_m = d;
      kin.relative_velocity_m_s = Vec3(-0.1, 0, 0);
      const ContactForce f = law.evaluate(kin, h);
      EXPECT_NEAR(f.normal_force_n, std::min(k * d, cap), 1e-9 * cap) << area;
      if (f.plastic && first_plastic < 0.0) first_plastic = d;
      commit_history(h, f);
    }
    EXPECT_NEAR(first_plastic, dy, 1.01 * step) << area;
    EXPECT_NEAR(h.plastic_overlap_m, 0.2 - dy, 1e-12) << area;
    double returned = 0.0;
    while (d > 0.0) {
      d -= step;
      kin.depth_m = d;
      kin.relative_velocity_m_s = Vec3(0.1, 0, 0);
      const ContactForce f = law.evaluate(kin, h);
      returned += f.normal_force_n * step;
      commit_history(h, f);
    }
    // Rectangle rule on a linear unloading over dy / step = 50 steps: within one step's force.
    EXPECT_NEAR(returned, cap * dy / 2.0, cap * step) << area;
  }
}

TEST(ViscoelasticPlastic, NeverAttractive) {
  ViscoelasticPlasticLaw law;
  ContactKinematics k;
  k.depth_m = 1e-4;
  k.area_m2 = 1.0;
  k.relative_velocity_m_s = Vec3(10.0, 0, 0);  // separating fast: k d + c v_approach < 0
  const ContactForce f = law.evaluate(k, {});
  EXPECT_EQ(f.normal_force_n, 0.0);
  EXPECT_EQ(f.force_on_a_n.norm(), 0.0);
}

TEST(Tangential, SticksBelowCoulombAndSlipsAtMuFn) {
  ViscoelasticPlasticLaw law;
  law.params.normal_stiffness_n_m = 1e6;
  law.params.normal_damping_n_s_m = 0.0;
  law.params.tangential_stiffness_n_m = 2e5;
  law.params.friction = 0.5;
  ContactHistoryState h;
  const double fn = 1e6 * 1e-3;  // 1000 N: limit 500 N
  const double vt = 0.01, dt = 1e-3;
  for (int i = 1; i <= 400; ++i) {
    ContactKinematics k;
    k.depth_m = 1e-3;
    k.area_m2 = 10.0;
    k.relative_velocity_m_s = Vec3(0, vt, 0);  // B slides +y relative to A
    k.dt_s = dt;
    const ContactForce f = law.evaluate(k, h);
    EXPECT_DOUBLE_EQ(f.normal_force_n, fn);
    const double spring = 2e5 * vt * dt * i;  // accumulated elastic shear: k_ts * displacement
    if (spring < 0.5 * fn - 1e-6) {
      EXPECT_FALSE(f.sliding);
      EXPECT_NEAR(f.tangential_force_n.y(), spring, 1e-9 * spring);  // A is dragged along +y
    } else if (spring > 0.5 * fn + 1e-6) {
      EXPECT_TRUE(f.sliding);
      EXPECT_NEAR(f.tangential_force_n.norm(), 0.5 * fn, 1e-12 * fn);
      EXPECT_GT(f.tangential_force_n.y(), 0.0);
    }
    EXPECT_NEAR(f.tangential_force_n.dot(k.normal), 0.0, 1e-12);
    commit_history(h, f);
  }
  // Reversal after slip: the spring unloads elastically from mu Fn.
  ContactKinematics k;
  k.depth_m = 1e-3;
  k.area_m2 = 10.0;
  k.relative_velocity_m_s = Vec3(0, -vt, 0);
  k.dt_s = dt;
  EXPECT_NEAR(law.evaluate(k, h).tangential_force_n.y(), 500.0 - 2e5 * vt * dt, 1e-9);
}

TEST(Tangential, HistorySurvivesRepeatedTrialEvaluations) {
  ViscoelasticPlasticLaw law;
  ContactHistoryState h;
  h.tangential_force_n = Vec3(0, 30.0, 0);
  const ContactHistoryState before = h;
  ContactKinematics k;
  k.depth_m = 2e-3;
  k.area_m2 = 1.0;
  k.relative_velocity_m_s = Vec3(-0.1, 0.02, 0.01);
  ContactForce first;
  for (int stage = 0; stage < 8; ++stage) {
    k.dt_s = 1e-4 * (stage % 4);  // RK stages at 0, dt/2, dt/2, dt, repeated (a rejected step)
    const ContactForce f = law.evaluate(k, h);
    EXPECT_EQ(h.tangential_force_n, before.tangential_force_n);
    if (stage == 3) first = f;
    if (stage == 7) {
      EXPECT_EQ(f.tangential_force_n, first.tangential_force_n);
    }
  }
  commit_history(h, first);
  EXPECT_EQ(h.tangential_force_n, first.next.tangential_force_n);
  EXPECT_NE(h.tangential_force_n, before.tangential_force_n);
}

TEST(Tangential, HistoryIsRotatedIntoTheNewTangentPlane) {
  const Vec3 f(0, 40.0, 0);
  const Vec3 n = Eigen::AngleAxisd(0.2, Vec3::UnitZ()) * Vec3::UnitX();  // normal turned 0.2 rad
  const Vec3 r = rotate_into_tangent_plane(f, n);
  EXPECT_NEAR(r.dot(n), 0.0, 1e-12);
  EXPECT_NEAR(r.norm(), 40.0, 1e-12);
  EXPECT_GT(r.y(), 0.0);
}

TEST(HertzMindlin, ForceDepthLawIsExact) {
  HertzMindlinLaw law;
  law.params.youngs_modulus_a_pa = 40e6;
  law.params.youngs_modulus_b_pa = 40e6;
  law.params.poisson_ratio_a = 0.3;
  law.params.poisson_ratio_b = 0.3;
  law.params.restitution = 0.2;
  law.params.validate();
  const double e_star = 40e6 / (2.0 * (1.0 - 0.09));  // equal materials: E/(2(1 - v^2))
  EXPECT_NEAR(law.params.effective_youngs_modulus_pa(), e_star, 1e-6);
  const double r_star = 0.15;
  for (double d : {1e-6, 1e-5, 1e-4, 1e-3, 1e-2}) {
    ContactKinematics k;
    k.depth_m = d;
    k.effective_radius_m = r_star;
    k.effective_mass_kg = 10.0;
    const ContactForce f = law.evaluate(k, {});
    const double exact = (4.0 / 3.0) * e_star * std::sqrt(r_star) * std::pow(d, 1.5);
    EXPECT_NEAR(f.normal_force_n, exact, 1e-14 * exact) << d;
    // Damping: 2 sqrt(5/6) |beta| sqrt(S_n m*) times the approach speed.
    k.relative_velocity_m_s = Vec3(-0.05, 0, 0);
    const double beta = std::log(0.2) / std::sqrt(std::log(0.2) * std::log(0.2) + kPi * kPi);
    const double sn = 2.0 * e_star * std::sqrt(r_star * d);
    const double damp = -2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(sn * 10.0) * 0.05;
    EXPECT_NEAR(law.evaluate(k, {}).normal_force_n, exact + damp, 1e-12 * (exact + damp)) << d;
  }
}

TEST(HertzMindlin, RollingFrictionOpposesRelativeSpin) {
  HertzMindlinLaw law;
  law.params.rolling_friction = 0.05;
  ContactKinematics k;
  k.depth_m = 1e-3;
  k.effective_radius_m = 0.2;
  k.relative_angular_velocity_rad_s = Vec3(0, 0, 3.0);
  const ContactForce f = law.evaluate(k, {});
  EXPECT_NEAR(f.torque_on_a_nm.z(), -0.05 * f.normal_force_n * 0.2, 1e-12 * f.normal_force_n);
}

TEST(HystereticLinear, RestitutionEqualsE) {
  for (double e : {0.1, 0.2, 0.5, 0.9}) {
    HystereticLinearLaw law;
    law.params.loading_stiffness_n_m = 2e6;
    law.params.restitution = e;
    law.params.validate();
    const double meff = 0.5 * 800.0;
    const double t = kPi * std::sqrt(meff / 2e6);
    const Collision c = collide(law, 800.0, 800.0, 0.8, -0.8, t / 20000.0);
    // Walton-Braun: loading energy K_nl d^2/2 returns as (K_nl d)^2/(2 K_nu) = e^2 of it, so the
    // rebound speed is e exactly; the O(dt) switch error at the turning point bounds the band.
    EXPECT_NEAR(c.restitution, e, 2e-4) << e;
    EXPECT_LT(c.momentum_error, 1e-12);
  }
}

TEST(Params, ValidateNamesTheKey) {
  ViscoelasticPlasticParams p;
  p.normal_stiffness_n_m = -1.0;
  try {
    p.validate("contact.pairs[0]");
    FAIL();
  } catch (const core::InputError& err) {
    EXPECT_NE(std::string(err.what()).find("contact.pairs[0].normal_stiffness"), std::string::npos);
  }
  HertzMindlinParams h;
  h.restitution = 0.0;
  EXPECT_THROW(h.validate(), core::InputError);
  HystereticLinearParams y;
  y.restitution = 1.5;
  EXPECT_THROW(y.validate(), core::InputError);
  ViscoelasticPlasticParams v;
  v.set_restitution(0.1);  // below exp(-2): no underdamped dashpot gives it
  EXPECT_THROW(v.validate("contact.ice_ice"), core::InputError);
}

// The dashpot reads damping_ratio whenever a restitution is set: a restitution assigned directly
// (without set_restitution) leaves the ratio at 0 (no damping at all) and is refused, naming the
// key; set_restitution gives a consistent pair, and so does a later set_restitution to another e.
TEST(Params, RestitutionWithoutItsDampingRatioIsRefused) {
  ViscoelasticPlasticParams p;
  p.restitution = 0.5;
  try {
    p.validate("contact.ice_ice");
    FAIL() << "a restitution without its damping ratio was accepted";
  } catch (const core::InputError& err) {
    const std::string what = err.what();
    EXPECT_NE(what.find("contact.ice_ice.damping_ratio"), std::string::npos) << what;
    EXPECT_NE(what.find("set_restitution"), std::string::npos) << what;
  }
  p.set_restitution(0.5);
  EXPECT_NO_THROW(p.validate());
  p.restitution = 0.3;  // the ratio still belongs to 0.5
  EXPECT_THROW(p.validate(), core::InputError);
  p.set_restitution(0.3);
  EXPECT_NO_THROW(p.validate());
  p.set_restitution(1.0);  // no damping: ratio 0
  EXPECT_EQ(p.damping_ratio, 0.0);
  EXPECT_NO_THROW(p.validate());
}

TEST(Params, RestitutionInvertsTheNoAttractionFormula) {
  // The library's e(zeta) against this file's independent atan form (valid below 1/sqrt(2)), and
  // the inverse.
  for (double zeta : {0.05, 0.3, 0.6}) {
    const double e = restitution_no_tension(zeta);
    EXPECT_NEAR(no_attraction_restitution(zeta), e, 1e-14);
    EXPECT_NEAR(damping_ratio_for_restitution(e), zeta, 1e-12);
  }
  EXPECT_NEAR(no_attraction_restitution(1.0 - 1e-12), kMinLinearRestitution, 1e-5);
  EXPECT_EQ(damping_ratio_for_restitution(1.0), 0.0);
}

// Central difference (symplectic Euler) on a linear spring: stable exactly while w dt <= 2.
double max_amplitude(double k, double m, double dt, int steps) {
  double x = 1.0, v = 0.0, amax = 0.0;
  for (int i = 0; i < steps; ++i) {
    v += dt * (-k * x / m);
    x += dt * v;
    amax = std::max(amax, std::abs(x));
  }
  return amax;
}

TEST(StableStep, CriticalStepIsTheCentralDifferenceLimit) {
  const double k = 3e6, m = 250.0;
  const double dtc = critical_time_step_s(k, m);
  EXPECT_NEAR(dtc, 2.0 / std::sqrt(k / m), 1e-15);
  EXPECT_LT(max_amplitude(k, m, 0.99 * dtc, 5000), 20.0);
  EXPECT_GT(max_amplitude(k, m, 1.01 * dtc, 5000), 1e6);
  // Damping shortens the limit: zeta = 0.5 gives (sqrt(1.25) - 0.5) of the undamped value.
  const double c = 0.5 * 2.0 * std::sqrt(k * m);
  EXPECT_NEAR(critical_time_step_s(k, m, c), dtc * (std::sqrt(1.25) - 0.5), 1e-15);
  // The field limit uses half the lightest floe's mass and the safety factor.
  EXPECT_NEAR(stable_time_step_s(k, 2.0 * m, 0.0, {0.25}), 0.25 * dtc, 1e-15);
}

TEST(StableStep, RefusesAStepAboveTheLimitWithTheLimitInTheMessage) {
  EXPECT_NO_THROW(require_stable_step(1e-4, 2e-4));
  try {
    require_stable_step(1e-3, 2.5e-4);
    FAIL();
  } catch (const core::InputError& err) {
    const std::string msg = err.what();
    EXPECT_NE(msg.find("integrator.step"), std::string::npos) << msg;
    EXPECT_NE(msg.find("0.00025"), std::string::npos) << msg;
  }
  EXPECT_THROW(critical_time_step_s(-1.0, 1.0), core::InputError);
  EXPECT_THROW(StableStepParams{1.5}.validate(), core::InputError);
  const ContactLaw hyst = HystereticLinearLaw{{1e6, 0.5, 1.0, 0.3}};
  EXPECT_NEAR(max_normal_stiffness_n_m(hyst, 1.0, 1e-3), 4e6, 1e-6);
}

}  // namespace
}  // namespace icesim::ice

namespace icesim::ice {
namespace {

TEST(ContactKinematics, RelativeVelocityAtThePointAndBalancedWrenches) {
  core::Pose pa, pb;
  pa.position = core::Vec3(0, 0, 0);
  pb.position = core::Vec3(2, 0, 0);
  core::Twist ta, tb;
  ta.linear = core::Vec3(1, 0, 0);
  ta.angular = core::Vec3(0, 0, 0.5);  // A spins: the point (1, 0, 0) moves +y at 0.5 m/s
  tb.linear = core::Vec3(-1, 0, 0);
  CommonPlaneResult cp;
  cp.in_contact = true;
  cp.depth_m = 0.01;
  cp.area_m2 = 0.2;
  cp.normal = core::Vec3::UnitX();
  cp.point = core::Vec3(1, 0, 0);
  const BodyState a{&pa, &ta, 1000.0, 2.0};
  const BodyState b{&pb, &tb, 3000.0, 6.0};
  const ContactKinematics k = contact_kinematics(cp, a, b, 1e-3);
  EXPECT_LT((k.relative_velocity_m_s - core::Vec3(-2, -0.5, 0)).norm(), 1e-15);
  EXPECT_DOUBLE_EQ(k.effective_mass_kg, 750.0);
  EXPECT_DOUBLE_EQ(k.effective_radius_m, 1.5);
  const BodyState hull{&pb, &tb, std::numeric_limits<double>::infinity(),
                       std::numeric_limits<double>::infinity()};
  EXPECT_DOUBLE_EQ(contact_kinematics(cp, a, hull, 1e-3).effective_mass_kg, 1000.0);
  EXPECT_DOUBLE_EQ(contact_kinematics(cp, a, hull, 1e-3).effective_radius_m, 2.0);
  const ContactForce f = ViscoelasticPlasticLaw{}.evaluate(k, {});
  core::Wrench wa, wb;
  contact_wrenches(f, cp.point, pa, pb, wa, wb);
  // Newton's third law: forces cancel, and so do the moments about any common point.
  EXPECT_LT((wa.force + wb.force).norm(), 1e-9);
  const core::Vec3 total_moment_origin = wa.moment + wb.moment + pb.position.cross(wb.force);
  EXPECT_LT(total_moment_origin.norm(), 1e-6);
  EXPECT_LT(wa.force.x(), 0.0);  // A is pushed back along -n
  const PairKey key = make_pair_key(9, 4);
  EXPECT_EQ(orientation_sign(key, 4), 1.0);
  EXPECT_EQ(orientation_sign(key, 9), -1.0);
}

}  // namespace
}  // namespace icesim::ice
