// The small-floe ("local plane") hydrodynamics against exact prism geometry and against the panel
// model: identical calm-water hydrostatics, O((kL)^2) agreement of the wave forces in long waves,
// and the surface-patch kinematics against the sea state's point kinematics.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "hydro/floe_hydrodynamics.hpp"
#include "hydro/prism_below_plane.hpp"
#include "hydro/sea_state.hpp"
#include "hydro/wetted_surface.hpp"
#include "ice/floe_shape.hpp"
#include "verification/box_floe.hpp"

namespace icesim {
namespace {

using core::Vec2;
using core::Vec3;

hydro::SeaEnvironment environment(const verification::BoxFloe& b) {
  hydro::SeaEnvironment env;
  env.density_kg_m3 = b.water_density_kg_m3;
  env.gravity_m_s2 = b.gravity_m_s2;
  env.stretching = hydro::Stretching::none;  // linear theory, as the comparisons assume
  return env;
}

hydro::SeaState regular_wave(const verification::BoxFloe& b, double amplitude_m,
                             double wavelength_m, double direction_rad = 0.0) {
  hydro::WaveComponents c;
  const double k = 2.0 * M_PI / wavelength_m;
  c.amplitude_m = {amplitude_m};
  c.k_rad_m = {k};
  c.omega_rad_s = {std::sqrt(b.gravity_m_s2 * k)};
  c.direction_rad = {direction_rad};
  c.phase_rad = {0.0};
  return hydro::SeaState(c, environment(b));
}

// A convex hexagon-like outline (not symmetric), so that products of inertia are not zero.
ice::FloeShape odd_floe() {
  const std::vector<Vec2> o = {{-1.2, -0.9}, {0.8, -1.1}, {1.5, -0.1},
                               {1.0, 1.0},   {-0.6, 1.2}, {-1.4, 0.3}};
  return ice::FloeShape(o, 0.6, 900.0);
}

hydro::FloeHydroParams params(hydro::FloeHydroModel m, double panel) {
  hydro::FloeHydroParams p;
  p.drag_coefficient = p.vertical_drag_coefficient = p.skin_friction_coefficient = 0.0;
  p.panel_size_m = panel;
  p.model = m;
  return p;
}

struct Wrench {
  Vec3 f, m;
};

Wrench evaluate(const hydro::FloeHydrodynamics& h, double t, const Vec3& pos, const core::Quat& q) {
  std::vector<double> p{pos.x(), pos.y(), pos.z()}, qq{q.w(), q.x(), q.y(), q.z()}, v(3, 0.0),
      w(3, 0.0), f(3), m(3);
  h.compute(t, p, qq, v, w, f, m);
  return {{f[0], f[1], f[2]}, {m[0], m[1], m[2]}};
}

TEST(PrismBelowPlane, MatchesClippedMeshVolumeAndCentroid) {
  const ice::FloeShape s = odd_floe();
  std::vector<double> ox, oy, sx(20), sy(20);
  for (const Vec2& v : s.outline_m()) {
    ox.push_back(v.x());
    oy.push_back(v.y());
  }
  // Poses from partly wet to fully submerged, tilted and upside down; the still-water plane
  // z = 0 in the global frame is s0 + g . r_b with g = R^T (0, 0, -1), s0 = -c_z.
  const double ht = 0.5 * s.thickness_m();
  int checked = 0;
  for (const double tilt_deg : {0.0, 7.0, 35.0, 150.0}) {
    for (const double cz : {-0.2, 0.1, 0.29, -0.5}) {
      core::Pose pose;
      pose.position = Vec3(0.3, -0.2, cz);
      pose.orientation =
          core::Quat(Eigen::AngleAxisd(tilt_deg * M_PI / 180.0, Vec3(0.6, 0.8, 0.0).normalized()) *
                     Eigen::AngleAxisd(0.4, Vec3::UnitZ()));
      const core::Mat3 rt = pose.orientation.toRotationMatrix().transpose();
      const hydro::PrismBelowPlane p =
          hydro::prism_below_plane(ox, oy, ht, -cz, rt * Vec3(0, 0, -1), sx, sy);
      // Reference: the mesh clipped exactly at z = 0 (divergence theorem), volume and the
      // depth integral int (-z) dV = V (-z_B, global).
      const hydro::SubmergedMoments m = hydro::calm_water_submerged(s.mesh(), pose);
      EXPECT_NEAR(p.volume_m3, m.volume_m3, 1e-12) << tilt_deg << " deg, z " << cz;
      if (m.volume_m3 > 1e-9) {
        const double zb = (pose.orientation * p.centroid_m).z() + cz;
        EXPECT_NEAR(-zb * p.volume_m3, m.depth_integral_m4, 1e-12) << tilt_deg << " deg, z " << cz;
        ++checked;
      }
    }
  }
  EXPECT_GE(checked, 12);
  // Level and half immersed: V = A t/2, centroid at the outline centroid, z = -t/4.
  const hydro::PrismBelowPlane half =
      hydro::prism_below_plane(ox, oy, ht, 0.0, Vec3(0, 0, -1), sx, sy);
  EXPECT_NEAR(half.volume_m3, s.waterplane_area_m2() * ht, 1e-13);
  EXPECT_NEAR(half.centroid_m.norm(), 0.5 * ht, 1e-13);
  EXPECT_EQ(hydro::prism_below_plane(ox, oy, ht, -2.0, Vec3(0, 0, -1), sx, sy).volume_m3, 0.0);
}

TEST(FloeLocalPlane, CalmWaterHydrostaticsEqualThePanelModel) {
  const verification::BoxFloe b;
  const ice::FloeShape s = odd_floe();
  const hydro::SeaState calm(environment(b));
  hydro::FloeHydrodynamics panel(calm, params(hydro::FloeHydroModel::panel, 0.0));
  hydro::FloeHydrodynamics local(calm, params(hydro::FloeHydroModel::local_plane, 0.0));
  const hydro::FloeHydroGeometry g{s.mesh(), s.outline_m(), s.thickness_m(), s.mass_kg()};
  panel.add_floe(g);
  local.add_floe(g);
  EXPECT_EQ(local.draught_m(0), panel.draught_m(0));
  const double weight = s.mass_kg() * b.gravity_m_s2;
  const double z_eq = s.free_floating_centre_height_m(b.water_density_kg_m3);
  for (const double dz : {0.0, 0.03, -0.05}) {
    for (const double tilt_deg : {0.0, 2.0, 10.0}) {
      const core::Quat q(Eigen::AngleAxisd(tilt_deg * M_PI / 180.0, Vec3(1, 2, 0).normalized()) *
                         Eigen::AngleAxisd(0.7, Vec3::UnitZ()));
      const Wrench a = evaluate(panel, 0.0, Vec3(5, -3, z_eq + dz), q);
      const Wrench c = evaluate(local, 0.0, Vec3(5, -3, z_eq + dz), q);
      // Both are exact for a planar surface (the panel clipping in calm water, the prism clip
      // always): only rounding differs.
      EXPECT_NEAR((a.f - c.f).norm(), 0.0, 1e-11 * weight) << dz << " m, " << tilt_deg << " deg";
      EXPECT_NEAR((a.m - c.m).norm(), 0.0, 1e-11 * weight) << dz << " m, " << tilt_deg << " deg";
    }
  }
  // Free-floating: the buoyancy carries the weight.
  EXPECT_NEAR(evaluate(local, 0.0, Vec3(0, 0, z_eq), core::Quat::Identity()).f.z(), weight,
              1e-12 * weight);
}

TEST(FloeLocalPlane, SurfacePatchMatchesPointKinematics) {
  hydro::WaveSpectrumParams sp;
  sp.hs_m = 3.0;
  sp.period_s = 10.0;
  hydro::RealisationParams rp;
  rp.components = 40;
  rp.seed = 7;
  rp.duration_s = 600.0;
  rp.spreading_s = 10.0;
  for (const double depth : {std::numeric_limits<double>::infinity(), 60.0}) {
    hydro::SeaEnvironment env;
    env.depth_m = depth;
    env.current_m_s = Vec3(0.2, -0.1, 0.0);
    const hydro::SeaState sea(sp, rp, env);
    // 70 points: more than one chunk of 64.
    const std::size_t n = 70;
    std::vector<double> x(n), y(n), z(n);
    for (std::size_t i = 0; i < n; ++i) {
      x[i] = 13.0 * i;
      y[i] = -7.0 * i;
      z[i] = -0.3 - 0.01 * i;
    }
    std::vector<std::vector<double>> o(14, std::vector<double>(n));
    sea.surface_patch(12.3, x, y, z,
                      {o[0],
                       o[1],
                       o[2],
                       o[3],
                       o[4],
                       o[5],
                       o[6],
                       o[7],
                       o[8],
                       o[9],
                       o[10],
                       o[11],
                       o[12],
                       o[13],
                       {},
                       {}});
    const double h = 1e-4;
    for (std::size_t i = 0; i < n; ++i) {
      const hydro::PointKinematics k = sea.kinematics_at(12.3, Vec3(x[i], y[i], z[i]));
      EXPECT_NEAR(o[0][i], sea.elevation_at(12.3, x[i], y[i]), 1e-12);
      // Slope against a central difference, error ~ h^2 k^3 a < 1e-9.
      const double ex =
          (sea.elevation_at(12.3, x[i] + h, y[i]) - sea.elevation_at(12.3, x[i] - h, y[i])) /
          (2 * h);
      const double ey =
          (sea.elevation_at(12.3, x[i], y[i] + h) - sea.elevation_at(12.3, x[i], y[i] - h)) /
          (2 * h);
      EXPECT_NEAR(o[1][i], ex, 1e-8);
      EXPECT_NEAR(o[2][i], ey, 1e-8);
      EXPECT_NEAR(o[3][i], k.velocity_m_s.x(), 1e-12);
      EXPECT_NEAR(o[4][i], k.velocity_m_s.y(), 1e-12);
      EXPECT_NEAR(o[5][i], k.velocity_m_s.z(), 1e-12);
      EXPECT_NEAR(o[6][i], k.acceleration_m_s2.x(), 1e-12);
      EXPECT_NEAR(o[7][i], k.acceleration_m_s2.y(), 1e-12);
      EXPECT_NEAR(o[8][i], k.acceleration_m_s2.z(), 1e-12);
      for (int d = 0; d < 3; ++d) EXPECT_EQ(o[9 + d][i], o[6 + d][i]);  // no weights: the same
    }
    // The a_z gradient against differences of point kinematics at a fixed stretched depth
    // (stretching none, below the troughs).
    hydro::SeaEnvironment lin = env;
    lin.stretching = hydro::Stretching::none;
    const hydro::SeaState sl(sp, rp, lin);
    std::vector<double> zd(n, -8.0);
    sl.surface_patch(4.0, x, y, zd,
                     {o[0],
                      o[1],
                      o[2],
                      o[3],
                      o[4],
                      o[5],
                      o[6],
                      o[7],
                      o[8],
                      o[9],
                      o[10],
                      o[11],
                      o[12],
                      o[13],
                      {},
                      {}});
    for (std::size_t i = 0; i < n; i += 7) {
      const auto az = [&](double dx, double dy) {
        return sl.kinematics_at(4.0, Vec3(x[i] + dx, y[i] + dy, -8.0)).acceleration_m_s2.z();
      };
      EXPECT_NEAR(o[12][i], (az(h, 0) - az(-h, 0)) / (2 * h), 1e-8);
      EXPECT_NEAR(o[13][i], (az(0, h) - az(0, -h)) / (2 * h), 1e-8);
    }
  }
}

// Amplitudes of the heave force and pitch moment about their means over one period (projection on
// cos and sin; exact for a trigonometric polynomial).
struct Amplitudes {
  double heave, pitch;
};
Amplitudes wave_amplitudes(const hydro::FloeHydrodynamics& h, const Vec3& pos, double omega) {
  const int n = 32;
  const double period = 2.0 * M_PI / omega;
  double fc = 0, fs = 0, mc = 0, ms = 0;
  for (int i = 0; i < n; ++i) {
    const double t = period * i / n;
    const Wrench w = evaluate(h, t, pos, core::Quat::Identity());
    fc += w.f.z() * std::cos(omega * t);
    fs += w.f.z() * std::sin(omega * t);
    mc += w.m.y() * std::cos(omega * t);
    ms += w.m.y() * std::sin(omega * t);
  }
  return {2.0 / n * std::hypot(fc, fs), 2.0 / n * std::hypot(mc, ms)};
}

TEST(FloeLocalPlane, LongWaveForcesAgreeWithThePanelModelToOrderKL2) {
  const verification::BoxFloe b;  // 2 m x 2 m x 0.5 m, draught 0.44 m
  const ice::FloeShape s = [&] {
    const double h = 0.5 * b.length_m;
    const std::vector<Vec2> o = {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
    return ice::FloeShape(o, b.thickness_m, b.ice_density_kg_m3);
  }();
  const hydro::FloeHydroGeometry g{s.mesh(), s.outline_m(), s.thickness_m(), s.mass_kg()};
  const Vec3 pos(0, 0, s.free_floating_centre_height_m(b.water_density_kg_m3));
  const double a = 0.005;  // small: the response is linear and the top stays dry
  for (const double kl : {0.05, 0.1, 0.2, 0.35, 0.5}) {
    const double k = kl / b.length_m;
    const hydro::SeaState sea = regular_wave(b, a, 2.0 * M_PI / k);
    hydro::FloeHydrodynamics panel(sea, params(hydro::FloeHydroModel::panel, 0.1));
    hydro::FloeHydrodynamics local(sea, params(hydro::FloeHydroModel::local_plane, 0.0));
    panel.add_floe(g);
    local.add_floe(g);
    const double omega = std::sqrt(b.gravity_m_s2 * k);
    const Amplitudes ap = wave_amplitudes(panel, pos, omega);
    const Amplitudes al = wave_amplitudes(local, pos, omega);
    const double eh = al.heave / ap.heave - 1.0, ep = al.pitch / ap.pitch - 1.0;
    std::printf("kL = %.2f: heave %.6g vs panel %.6g (%+.2e), pitch %.6g vs %.6g (%+.2e)\n", kl,
                al.heave, ap.heave, eh, al.pitch, ap.pitch, ep);
    // Heave: the panel force is rho g a A e^{-kd} sinc(kL/2) (box_floe.hpp); the local plane
    // with the equivalent-disc average gives rho g a A (2 J1(u)/u) (1 - kd e^{-kd/2}), u = kR:
    // the square's curvature term (kL)^2/24 against the disc's (kL)^2/(8 pi) leaves 0.002 (kL)^2,
    // plus O((kd)^3) (d/L = 0.22). Pitch: the wedge lever arm is exact to O((kL)^2) ((kL)^2/40 for
    // the square against (kL)^2/(12 pi) for the disc filter), the depth decay of the bottom
    // pressure to O((kd)^2), and the side pressure is O(kd) of the total. Tolerance
    // (kL)^2/10 + 1e-3 (the 0.1 m panel rule ~ 1e-4) bounds both with a margin and fails if either
    // error were first order in kL.
    const double tol = kl * kl / 10.0 + 1e-3;
    EXPECT_LT(std::abs(eh), tol) << "kL = " << kl;
    EXPECT_LT(std::abs(ep), tol) << "kL = " << kl;
  }
}

// A near-circular floe (24-gon, 10 m across) in shorter waves: with the equivalent-disc average
// the local plane's heave force and pitch moment follow the pressure integral beyond kL ~ 1,
// where the point values at the centre (no average) overshoot by the factor 1 / (2 J1(u)/u).
TEST(FloeLocalPlane, WaterplaneAverageFollowsThePanelModelInShorterWaves) {
  const verification::BoxFloe b;
  std::vector<Vec2> o;
  for (int i = 0; i < 24; ++i)
    o.emplace_back(5.0 * std::cos(i * M_PI / 12), 5.0 * std::sin(i * M_PI / 12));
  const ice::FloeShape s(o, 0.5, 900.0);
  const hydro::FloeHydroGeometry g{s.mesh(), s.outline_m(), s.thickness_m(), s.mass_kg()};
  const Vec3 pos(0, 0, s.free_floating_centre_height_m(b.water_density_kg_m3));
  const double l = s.equivalent_diameter_m();
  for (const double kl : {0.5, 1.0, 2.0}) {
    const double k = kl / l;
    const hydro::SeaState sea = regular_wave(b, 0.01, 2.0 * M_PI / k);
    hydro::FloeHydrodynamics panel(sea, params(hydro::FloeHydroModel::panel, 0.5));
    hydro::FloeHydroParams pa = params(hydro::FloeHydroModel::local_plane, 0.0), pn = pa;
    pn.waterplane_average = false;
    hydro::FloeHydrodynamics avg(sea, pa), point(sea, pn);
    panel.add_floe(g);
    avg.add_floe(g);
    point.add_floe(g);
    const double omega = std::sqrt(b.gravity_m_s2 * k);
    const Amplitudes ap = wave_amplitudes(panel, pos, omega);
    const Amplitudes aa = wave_amplitudes(avg, pos, omega);
    const Amplitudes an = wave_amplitudes(point, pos, omega);
    std::printf(
        "disc kL = %.1f: heave avg %+.2e point %+.2e, pitch avg %+.2e point %+.2e (vs panel)\n", kl,
        aa.heave / ap.heave - 1, an.heave / ap.heave - 1, aa.pitch / ap.pitch - 1,
        an.pitch / ap.pitch - 1);
    EXPECT_LT(std::abs(aa.heave / ap.heave - 1), 0.02) << kl;
    EXPECT_LT(std::abs(aa.pitch / ap.pitch - 1), 0.05) << kl;
  }
}

}  // namespace
}  // namespace icesim
