// Verification of SeaState kinematics against closed-form linear (Airy) theory
// (DNV-RP-C205 sec. 3.2.2, Table 3-1), conservation laws by finite differences, and stretching.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "core/errors.hpp"
#include "hydro/dispersion.hpp"
#include "hydro/sea_state.hpp"

using namespace icesim::hydro;
using icesim::core::Vec3;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double g = 9.80665;
constexpr double rho = 1025.0;

WaveComponents regular_wave(double a, double omega, double depth, double dir, double phase) {
  WaveComponents c;
  c.amplitude_m = {a};
  c.omega_rad_s = {omega};
  c.k_rad_m = {wave_number(omega, depth, g)};
  c.direction_rad = {dir};
  c.phase_rad = {phase};
  return c;
}

SeaEnvironment environment(double depth, Stretching st = Stretching::none) {
  SeaEnvironment e;
  e.depth_m = depth;
  e.density_kg_m3 = rho;
  e.gravity_m_s2 = g;
  e.stretching = st;
  return e;
}

// Closed-form Airy values, written directly with cosh/sinh (or exp in deep water), evaluated at
// profile depth zp and phase from the actual point.
PointKinematics airy(double a, double omega, double depth, double dir, double phase, double t,
                     const Vec3& p, double zp) {
  const double k = wave_number(omega, depth, g);
  const double psi = k * (p.x() * std::cos(dir) + p.y() * std::sin(dir)) - omega * t + phase;
  double ch, sh, pr;
  if (std::isinf(depth)) {
    ch = sh = pr = std::exp(k * zp);
  } else {
    ch = std::cosh(k * (zp + depth)) / std::sinh(k * depth);
    sh = std::sinh(k * (zp + depth)) / std::sinh(k * depth);
    pr = std::cosh(k * (zp + depth)) / std::cosh(k * depth);
  }
  PointKinematics r;
  const double uh = a * omega * ch * std::cos(psi);
  const double ah = a * omega * omega * ch * std::sin(psi);
  r.velocity_m_s = {uh * std::cos(dir), uh * std::sin(dir), a * omega * sh * std::sin(psi)};
  r.acceleration_m_s2 = {ah * std::cos(dir), ah * std::sin(dir),
                         -a * omega * omega * sh * std::cos(psi)};
  r.dynamic_pressure_pa = rho * g * a * pr * std::cos(psi);
  return r;
}

// |got - want| <= tol * scale for every entry; scale is the amplitude of the quantity at that
// depth, so zero crossings of cos psi do not demand absolute precision relative to ~0.
void expect_close(const PointKinematics& got, const PointKinematics& want, double vel_scale,
                  double acc_scale, double p_scale, double tol) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(got.velocity_m_s[i], want.velocity_m_s[i], tol * vel_scale) << i;
    EXPECT_NEAR(got.acceleration_m_s2[i], want.acceleration_m_s2[i], tol * acc_scale) << i;
  }
  EXPECT_NEAR(got.dynamic_pressure_pa, want.dynamic_pressure_pa, tol * p_scale);
}

// A short-crested realisation for the finite-difference checks.
SeaState irregular(double depth, Stretching st) {
  WaveSpectrumParams sp;
  sp.hs_m = 3.0;
  sp.period_s = 9.0;
  RealisationParams rp;
  rp.components = 40;
  rp.seed = 7;
  rp.duration_s = 1800.0;
  rp.direction_rad = 0.3;
  rp.spreading_s = 8.0;
  return SeaState(sp, rp, environment(depth, st));
}

}  // namespace

// Regular wave, deep and finite depth, at points from near the surface to near the bed: the
// closed form to 1e-12 of the local amplitude (a omega e^kz etc.; the only differences are the
// exponent form of cosh/sinh and summation order, a few ulps).
TEST(SeaState, RegularWaveMatchesClosedFormAiry) {
  struct Case {
    double depth, omega;
  };
  for (const Case& cs : {Case{inf, 0.8}, Case{20.0, 0.6}, Case{5.0, 0.9}, Case{200.0, 0.4}}) {
    const double a = 1.5, dir = 0.52, phase = 0.4;
    const SeaState sea(regular_wave(a, cs.omega, cs.depth, dir, phase), environment(cs.depth));
    const double k = wave_number(cs.omega, cs.depth, g);
    for (double t : {0.0, 3.7, 1234.5}) {
      // Points from just below the lowest trough (z = -a - 0.1) to near the bed (or 4/k down).
      for (double zf : {0.0, 0.3, 0.6, 0.95}) {
        const double bottom = std::isinf(cs.depth) ? 4.0 / k : cs.depth;
        const double z = -(a + 0.1) - zf * (bottom - a - 0.1);
        for (const Vec3& p : {Vec3(0.0, 0.0, z), Vec3(13.0, -7.0, z), Vec3(-150.0, 42.0, z)}) {
          const PointKinematics want = airy(a, cs.omega, cs.depth, dir, phase, t, p, z);
          const double ch = std::isinf(cs.depth)
                                ? std::exp(k * z)
                                : std::cosh(k * (z + cs.depth)) / std::sinh(k * cs.depth);
          expect_close(sea.kinematics_at(t, p), want, a * cs.omega * ch,
                       a * cs.omega * cs.omega * ch, rho * g * a, 1e-12);
        }
        const double psi = k * (13.0 * std::cos(dir) - 7.0 * std::sin(dir)) - cs.omega * t + phase;
        EXPECT_NEAR(sea.elevation_at(t, 13.0, -7.0), a * std::cos(psi), 1e-12 * a);
      }
    }
  }
}

TEST(SeaState, CurrentAddsToVelocityOnly) {
  SeaEnvironment env = environment(30.0);
  env.current_m_s = Vec3(0.7, -0.2, 0.0);
  const SeaState with(regular_wave(1.0, 0.7, 30.0, 0.0, 0.0), env);
  const SeaState without(regular_wave(1.0, 0.7, 30.0, 0.0, 0.0), environment(30.0));
  const Vec3 p(3.0, 4.0, -2.0);
  const PointKinematics a = with.kinematics_at(5.0, p), b = without.kinematics_at(5.0, p);
  EXPECT_EQ(a.velocity_m_s, b.velocity_m_s + env.current_m_s);
  EXPECT_EQ(a.acceleration_m_s2, b.acceleration_m_s2);
  EXPECT_EQ(a.dynamic_pressure_pa, b.dynamic_pressure_pa);
  EXPECT_EQ(with.current(), env.current_m_s);
}

TEST(SeaState, CalmWaterHasOnlyTheCurrent) {
  SeaEnvironment env = environment(inf, Stretching::wheeler);
  env.current_m_s = Vec3(0.5, 0.1, 0.0);
  const SeaState calm(env);
  EXPECT_EQ(calm.components().size(), 0u);
  EXPECT_EQ(calm.elevation_at(10.0, 1.0, 2.0), 0.0);
  const PointKinematics k = calm.kinematics_at(10.0, Vec3(1.0, 2.0, -3.0));
  EXPECT_EQ(k.velocity_m_s, env.current_m_s);
  EXPECT_EQ(k.acceleration_m_s2, Vec3::Zero());
  EXPECT_EQ(k.dynamic_pressure_pa, 0.0);
  EXPECT_TRUE(std::isinf(calm.water_depth()));
  EXPECT_EQ(calm.water_density(), rho);
  EXPECT_EQ(calm.gravity(), g);
}

// One batch call over many points equals the per-point calls exactly (no state carried between
// points), with Wheeler stretching and points above and below the surface.
TEST(SeaState, BatchEqualsPerPointCalls) {
  const SeaState sea = irregular(40.0, Stretching::wheeler);
  const std::size_t n = 97;
  std::vector<double> x(n), y(n), z(n), u(n), v(n), w(n), ax(n), ay(n), az(n), p(n), eta(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = -200.0 + 4.1 * static_cast<double>(i);
    y[i] = 50.0 * std::sin(0.3 * static_cast<double>(i));
    z[i] = -39.0 + 0.42 * static_cast<double>(i);  // up to +1.7 m, above some crests
  }
  const double t = 77.7;
  sea.kinematics(t, x, y, z, u, v, w, ax, ay, az, p);
  sea.elevation(t, x, y, eta);
  for (std::size_t i = 0; i < n; ++i) {
    const PointKinematics k = sea.kinematics_at(t, Vec3(x[i], y[i], z[i]));
    EXPECT_EQ(k.velocity_m_s, Vec3(u[i], v[i], w[i]));
    EXPECT_EQ(k.acceleration_m_s2, Vec3(ax[i], ay[i], az[i]));
    EXPECT_EQ(k.dynamic_pressure_pa, p[i]);
    EXPECT_EQ(sea.elevation_at(t, x[i], y[i]), eta[i]);
  }
  std::vector<double> short_out(n - 1);
  EXPECT_THROW(sea.kinematics(t, x, y, z, u, v, w, ax, ay, az, short_out), icesim::core::RunError);
}

// The fused pass (one cos/sin per component and point) returns what kinematics() and
// elevation() return separately: the kinematics bit for bit (the same kernel), the elevation to
// 1e-12 of the amplitude sum (only the grouping of the phase sum differs, a few ulps).
TEST(SeaState, KinematicsWithElevationEqualsTheTwoCalls) {
  for (const double depth : {40.0, inf}) {
    for (const Stretching st : {Stretching::wheeler, Stretching::none}) {
      const SeaState sea = irregular(depth, st);
      const std::size_t n = 301;  // more than one chunk of points
      std::vector<double> x(n), y(n), z(n), u(n), v(n), w(n), ax(n), ay(n), az(n), p(n), eta(n);
      std::vector<double> u2(n), v2(n), w2(n), ax2(n), ay2(n), az2(n), p2(n), eta2(n);
      double amplitude_sum = 0.0;
      for (const double a : sea.components().amplitude_m) amplitude_sum += a;
      for (std::size_t i = 0; i < n; ++i) {
        x[i] = -300.0 + 2.1 * static_cast<double>(i);
        y[i] = 40.0 * std::cos(0.2 * static_cast<double>(i));
        z[i] = -39.0 + 0.14 * static_cast<double>(i);  // up to +3 m, above some crests
      }
      const double t = 123.4;
      sea.kinematics(t, x, y, z, u, v, w, ax, ay, az, p);
      sea.elevation(t, x, y, eta);
      sea.kinematics_with_elevation(t, x, y, z, u2, v2, w2, ax2, ay2, az2, p2, eta2);
      for (std::size_t i = 0; i < n; ++i) {
        EXPECT_EQ(u[i], u2[i]);
        EXPECT_EQ(v[i], v2[i]);
        EXPECT_EQ(w[i], w2[i]);
        EXPECT_EQ(ax[i], ax2[i]);
        EXPECT_EQ(ay[i], ay2[i]);
        EXPECT_EQ(az[i], az2[i]);
        EXPECT_EQ(p[i], p2[i]);
        EXPECT_NEAR(eta[i], eta2[i], 1e-12 * amplitude_sum);
      }
    }
  }
}

// Finite but very deep water with short waves (k h ~ 2800): e^-2kh and, at the bed, e^kz
// underflow to zero; the kinematics stay finite and equal the deep-water values near the surface
// (the depth terms are below 1e-300 there) and vanish at the bed.
TEST(SeaState, ShortWavesOverVeryDeepFiniteWaterStayFinite) {
  const double depth = 3000.0, omega = 3.0;
  const SeaState finite(regular_wave(0.5, omega, depth, 0.4, 0.1), environment(depth));
  const SeaState deep(regular_wave(0.5, omega, inf, 0.4, 0.1), environment(inf));
  for (const double zp : {-0.5, -5.0, -depth}) {
    const PointKinematics a = finite.kinematics_at(2.0, Vec3(3.0, -1.0, zp));
    const PointKinematics b = deep.kinematics_at(2.0, Vec3(3.0, -1.0, zp));
    for (int i = 0; i < 3; ++i) {
      ASSERT_TRUE(std::isfinite(a.velocity_m_s[i]) && std::isfinite(a.acceleration_m_s2[i]));
      EXPECT_NEAR(a.velocity_m_s[i], b.velocity_m_s[i], 1e-12);
      EXPECT_NEAR(a.acceleration_m_s2[i], b.acceleration_m_s2[i], 1e-12);
    }
    EXPECT_NEAR(a.dynamic_pressure_pa, b.dynamic_pressure_pa, 1e-8);
  }
}

// Continuity du/dx + dv/dy + dw/dz = 0 and the linearised Euler/Bernoulli relations
// rho du/dt = -dp/dx, rho dw/dt = -dp/dz, by central differences (step 1e-3 m, 1e-3 s). The
// truncation error is ~ step^2 k^2 / 6 ~ 1e-7 of the terms and rounding ~ eps / step ~ 1e-13,
// so 1e-6 of the size of the individual terms is a safe bound, and far below any real error.
TEST(SeaState, ContinuityAndLinearisedBernoulliByFiniteDifferences) {
  for (double depth : {inf, 25.0}) {
    const SeaState sea = irregular(depth, Stretching::none);
    const double h = 1e-3, dt = 1e-3, t = 321.0;
    for (const Vec3& p0 : {Vec3(0.0, 0.0, -1.0), Vec3(35.0, -12.0, -6.0), Vec3(-8.0, 3.0, -15.0)}) {
      auto at = [&](const Vec3& d, double dtt = 0.0) { return sea.kinematics_at(t + dtt, p0 + d); };
      const PointKinematics c = at(Vec3::Zero());
      const Vec3 ex(h, 0, 0), ey(0, h, 0), ez(0, 0, h);
      const double dudx = (at(ex).velocity_m_s.x() - at(-ex).velocity_m_s.x()) / (2 * h);
      const double dvdy = (at(ey).velocity_m_s.y() - at(-ey).velocity_m_s.y()) / (2 * h);
      const double dwdz = (at(ez).velocity_m_s.z() - at(-ez).velocity_m_s.z()) / (2 * h);
      const double scale = std::abs(dudx) + std::abs(dvdy) + std::abs(dwdz);
      ASSERT_GT(scale, 1e-3);
      EXPECT_NEAR(dudx + dvdy + dwdz, 0.0, 1e-6 * scale) << p0.transpose();

      const double dpdx = (at(ex).dynamic_pressure_pa - at(-ex).dynamic_pressure_pa) / (2 * h);
      const double dpdy = (at(ey).dynamic_pressure_pa - at(-ey).dynamic_pressure_pa) / (2 * h);
      const double dpdz = (at(ez).dynamic_pressure_pa - at(-ez).dynamic_pressure_pa) / (2 * h);
      const Vec3 grad_p(dpdx, dpdy, dpdz);
      EXPECT_NEAR((rho * c.acceleration_m_s2 + grad_p).norm(), 0.0, 1e-6 * grad_p.norm());
      // The reported acceleration is the local time derivative of the velocity.
      const Vec3 dudt =
          (at(Vec3::Zero(), dt).velocity_m_s - at(Vec3::Zero(), -dt).velocity_m_s) / (2 * dt);
      EXPECT_NEAR((dudt - c.acceleration_m_s2).norm(), 0.0, 1e-6 * dudt.norm());
    }
    // Linear free-surface condition p_dyn = rho g eta at z = 0 (Airy, DNV Table 3-1), where z = 0
    // is wetted (eta > 0; above eta the values are clamped to the surface ones).
    double amplitude_sum = 0.0;
    for (double am : sea.components().amplitude_m) amplitude_sum += am;
    int checked = 0;
    for (double x = 0.0; x < 500.0 && checked < 3; x += 7.0) {
      const double eta = sea.elevation_at(t, x, 1.0);
      if (eta <= 0.05) continue;
      EXPECT_NEAR(sea.kinematics_at(t, Vec3(x, 1.0, 0.0)).dynamic_pressure_pa, rho * g * eta,
                  1e-12 * rho * g * amplitude_sum);
      ++checked;
    }
    EXPECT_EQ(checked, 3);
  }
}

// Wheeler stretching of a regular wave: at depth z below the crest or trough eta the kinematics
// are the Airy ones at z' = h (z - eta) / (h + eta) (deep: z - eta); the surface sees z' = 0, the
// bed z' = -h, points above the surface the surface values, and p_dyn = rho g eta at the surface.
TEST(SeaState, WheelerStretching) {
  for (double depth : {inf, 15.0}) {
    const double a = 1.2, omega = 0.7, dir = -0.3, phase = 1.1;
    const SeaState sea(regular_wave(a, omega, depth, dir, phase),
                       environment(depth, Stretching::wheeler));
    for (double t : {0.0, 2.0, 4.5, 7.0}) {
      const double x = 3.0, y = -2.0;
      const double eta = sea.elevation_at(t, x, y);
      auto stretched = [&](double z) {
        return std::isinf(depth) ? z - eta : depth * (z - eta) / (depth + eta);
      };
      // Profile factors are largest at z' = 0: 1 (deep) or coth(kh).
      const double kh = wave_number(omega, depth, g) * depth;
      const double scale_v = a * omega * (std::isinf(depth) ? 1.0 : 1.0 / std::tanh(kh));
      for (double z : {eta, eta - 0.5, eta - 5.0, std::isinf(depth) ? -30.0 : -depth}) {
        const Vec3 p(x, y, z);
        const PointKinematics want = airy(a, omega, depth, dir, phase, t, p, stretched(z));
        expect_close(sea.kinematics_at(t, p), want, scale_v, omega * scale_v, rho * g * a, 1e-12);
      }
      // At the surface: total pressure zero, i.e. p_dyn = rho g eta.
      EXPECT_NEAR(sea.kinematics_at(t, Vec3(x, y, eta)).dynamic_pressure_pa, rho * g * eta,
                  1e-12 * rho * g * a);
      // Above the surface: the surface values.
      const PointKinematics above = sea.kinematics_at(t, Vec3(x, y, eta + 2.0));
      const PointKinematics at = sea.kinematics_at(t, Vec3(x, y, eta));
      EXPECT_EQ(above.velocity_m_s, at.velocity_m_s);
      EXPECT_EQ(above.dynamic_pressure_pa, at.dynamic_pressure_pa);
    }
  }
}

TEST(SeaState, EnvironmentValidationNamesTheKey) {
  auto message = [](SeaEnvironment e) {
    try {
      e.validate();
    } catch (const icesim::core::InputError& ex) {
      return std::string(ex.what());
    }
    return std::string("no error");
  };
  SeaEnvironment e;
  e.depth_m = -3.0;
  EXPECT_EQ(message(e), "water.depth: expected a positive number, got -3");
  e = {};
  e.density_kg_m3 = 0.0;
  EXPECT_NE(message(e).find("water.density"), std::string::npos);
  e = {};
  e.current_m_s.x() = std::nan("");
  EXPECT_NE(message(e).find("current.velocity"), std::string::npos);
  WaveComponents bad = regular_wave(1.0, 0.5, inf, 0.0, 0.0);
  bad.amplitude_m[0] = -1.0;
  EXPECT_THROW(SeaState(bad, SeaEnvironment{}), icesim::core::InputError);
}
