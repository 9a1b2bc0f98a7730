// Floe hydrodynamics: wetted-surface clipping, hydrostatics, Froude-Krylov pressure integration
// against the closed-form box results (tests/verification/box_floe.hpp), added mass, drag.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/errors.hpp"
#include "hydro/floe_added_mass.hpp"
#include "hydro/floe_hydrodynamics.hpp"
#include "hydro/sea_state.hpp"
#include "hydro/wetted_surface.hpp"
#include "ice/floe_shape.hpp"
#include "verification/box_floe.hpp"

namespace icesim {
namespace {

using core::Vec2;
using core::Vec3;

ice::FloeShape box_shape(const verification::BoxFloe& b) {
  const double hl = 0.5 * b.length_m, hw = 0.5 * b.width_m;
  const std::vector<Vec2> o = {{-hl, -hw}, {hl, -hw}, {hl, hw}, {-hl, hw}};
  return ice::FloeShape(o, b.thickness_m, b.ice_density_kg_m3);
}

hydro::FloeHydroGeometry geometry(const ice::FloeShape& s) {
  return {s.mesh(), s.outline_m(), s.thickness_m(), s.mass_kg()};
}

hydro::SeaEnvironment environment(const verification::BoxFloe& b) {
  hydro::SeaEnvironment env;
  env.density_kg_m3 = b.water_density_kg_m3;
  env.gravity_m_s2 = b.gravity_m_s2;
  env.stretching = hydro::Stretching::none;  // linear theory, as the closed forms assume
  return env;
}

// One deep-water regular wave along +x.
hydro::SeaState regular_wave(const verification::BoxFloe& b, double amplitude_m,
                             double wavelength_m) {
  hydro::WaveComponents c;
  const double k = 2.0 * M_PI / wavelength_m;
  c.amplitude_m = {amplitude_m};
  c.k_rad_m = {k};
  c.omega_rad_s = {std::sqrt(b.gravity_m_s2 * k)};  // deep-water dispersion w^2 = g k
  c.direction_rad = {0.0};
  c.phase_rad = {0.0};
  return hydro::SeaState(c, environment(b));
}

struct FloeState {
  std::vector<double> p{0, 0, 0}, q{1, 0, 0, 0}, v{0, 0, 0}, w{0, 0, 0};
};

struct WrenchOut {
  Vec3 f, m;
};

WrenchOut evaluate(const hydro::FloeHydrodynamics& h, double t, const FloeState& s) {
  std::vector<double> f(3), m(3);
  h.compute(t, s.p, s.q, s.v, s.w, f, m);
  return {{f[0], f[1], f[2]}, {m[0], m[1], m[2]}};
}

hydro::FloeHydroParams no_drag(double panel) {
  hydro::FloeHydroParams p;
  p.drag_coefficient = p.vertical_drag_coefficient = p.skin_friction_coefficient = 0.0;
  p.panel_size_m = panel;
  return p;
}

TEST(WettedSurface, RefinedMeshStaysClosedWithTheSameVolume) {
  const verification::BoxFloe b;
  const core::TriangleMesh m = box_shape(b).mesh();
  const core::TriangleMesh r = hydro::refine_mesh(m, 0.3);
  EXPECT_TRUE(r.is_closed());
  EXPECT_GT(r.triangle_count(), 10 * m.triangle_count());
  EXPECT_NEAR(r.volume_m3(), m.volume_m3(), 1e-12 * m.volume_m3());
  // No panel edge longer than requested.
  for (std::size_t t = 0; t < r.triangle_count(); ++t) {
    const auto& tr = r.triangles()[t];
    for (int e = 0; e < 3; ++e)
      EXPECT_LE((r.vertices()[tr[e]] - r.vertices()[tr[(e + 1) % 3]]).norm(), 0.3 + 1e-12);
  }
}

TEST(WettedSurface, ClippedTriangleKeepsExactWetArea) {
  // A vertical right triangle crossing the waterline: legs 2 (x) and 2 (z), z from -1 to 1.
  const Vec3 a(0, 0, -1), b(2, 0, -1), c(0, 0, 1);
  double x[6], y[6], z[6], wx[6], wy[6], wz[6];
  const hydro::QuadratureSink s{x, y, z, wx, wy, wz};
  const std::size_t n = hydro::clip_wet_triangle(a, b, c, 1.0, 1.0, -1.0, s, 0);
  ASSERT_EQ(n, 6u);
  double area = 0.0, zmoment = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    area += std::abs(wy[i]);  // normal along -y
    zmoment += z[i] * std::abs(wy[i]);
  }
  // Wet part: trapezoid between z = -1 (width 2) and z = 0 (width 1): area 1.5, and
  // integral z dA = integral_{-1}^{0} z (1 - z) dz = -1/2 - 1/3.
  EXPECT_NEAR(area, 1.5, 1e-14);
  EXPECT_NEAR(zmoment, -5.0 / 6.0, 1e-14);
  // One wet vertex (depths prescribed): crossings at the midpoints of a-b and a-c, legs 1 and 1.
  EXPECT_EQ(hydro::clip_wet_triangle(a, b, c, 1.0, -1.0, -1.0, s, 0), 3u);
  double a1 = 0.0;
  for (int i = 0; i < 3; ++i) a1 += std::abs(wy[i]);
  EXPECT_NEAR(a1, 0.5, 1e-14);
  EXPECT_EQ(hydro::clip_wet_triangle(a, b, c, -1.0, -1.0, -1.0, s, 0), 0u);
}

TEST(FloeHydrodynamics, BoxFloatsAtArchimedesDraught) {
  const verification::BoxFloe b;
  const ice::FloeShape shape = box_shape(b);
  const hydro::SeaState calm(environment(b));
  hydro::FloeHydrodynamics h(calm, no_drag(0.5));
  h.add_floe(geometry(shape));
  EXPECT_NEAR(h.draught_m(0), b.draught_m(), 1e-15);
  FloeState s;
  s.p[2] = shape.free_floating_centre_height_m(b.water_density_kg_m3);
  const WrenchOut w = evaluate(h, 0.0, s);
  const double weight = b.mass_kg() * b.gravity_m_s2;
  // Exact clipping and a degree-2 rule: only rounding remains.
  EXPECT_NEAR(w.f.z(), weight, 1e-12 * weight);
  EXPECT_NEAR(w.f.x(), 0.0, 1e-9 * weight);
  EXPECT_NEAR(w.m.norm(), 0.0, 1e-9 * weight);
  // Root of F_z(z) = m g by secant: the floating draught to 1e-6 m (and far better).
  double z0 = s.p[2] - 0.05, z1 = s.p[2] + 0.03;
  const auto net = [&](double z) {
    s.p[2] = z;
    return evaluate(h, 0.0, s).f.z() - weight;
  };
  double f0 = net(z0), f1 = net(z1);
  for (int it = 0; it < 20 && std::abs(f1) > 1e-9 * weight; ++it) {
    const double z2 = z1 - f1 * (z1 - z0) / (f1 - f0);
    z0 = z1;
    f0 = f1;
    z1 = z2;
    f1 = net(z1);
  }
  EXPECT_NEAR(0.5 * b.thickness_m - z1, b.draught_m(), 1e-6);
  // Heave stiffness dF/dz = -rho g A_wp, exact for a wall-sided box.
  s.p[2] = z1 + 0.01;
  const double k = -(evaluate(h, 0.0, s).f.z() - weight) / 0.01;
  EXPECT_NEAR(k, b.heave_stiffness_n_m(), 1e-9 * b.heave_stiffness_n_m());
}

TEST(FloeHydrodynamics, SubmergedMomentsOfABox) {
  const verification::BoxFloe b;
  const ice::FloeShape shape = box_shape(b);
  core::Pose pose;
  pose.position.z() = shape.free_floating_centre_height_m(b.water_density_kg_m3);
  const hydro::SubmergedMoments m = hydro::calm_water_submerged(shape.mesh(), pose);
  const double d = b.draught_m(), a = b.waterplane_area_m2();
  EXPECT_NEAR(m.volume_m3, a * d, 1e-13);
  EXPECT_NEAR(m.depth_integral_m4, 0.5 * a * d * d, 1e-13);  // integral of -z over [-d, 0]
}

// Amplitude of the heave force oscillation about its mean over one wave period, by projecting
// onto cos(w t) (the wave crest passes x = 0 at t = 0).
double heave_force_amplitude(const hydro::FloeHydrodynamics& h, const FloeState& s, double omega,
                             double static_force) {
  const int n = 64;
  const double period = 2.0 * M_PI / omega;
  double c = 0.0;
  for (int i = 0; i < n; ++i) {
    const double t = period * i / n;
    c += (evaluate(h, t, s).f.z() - static_force) * std::cos(omega * t);
  }
  return 2.0 * c / n;  // the trapezoidal rule is exact for a trigonometric polynomial
}

TEST(FloeHydrodynamics, FroudeKrylovHeaveForceMatchesClosedFormForABox) {
  const verification::BoxFloe b;
  const ice::FloeShape shape = box_shape(b);
  FloeState s;
  s.p[2] = shape.free_floating_centre_height_m(b.water_density_kg_m3);
  const double a = 0.01;  // small: the top stays dry, the response linear
  const double weight = b.mass_kg() * b.gravity_m_s2;
  // Wavelengths from 20 floe lengths (sinc ~ 1) to 1.25 floe lengths (sinc = 0.23).
  for (const double ratio : {20.0, 5.0, 2.0, 1.25}) {
    const double lambda = ratio * b.length_m;
    const double k = 2.0 * M_PI / lambda;
    const hydro::SeaState sea = regular_wave(b, a, lambda);
    hydro::FloeHydroParams p = no_drag(0.1);
    p.diffraction = false;
    hydro::FloeHydrodynamics h(sea, p);
    h.add_floe(geometry(shape));
    const double expected = b.heave_froude_krylov_amplitude_n(a, k);
    const double got = heave_force_amplitude(h, s, std::sqrt(b.gravity_m_s2 * k), weight);
    // Only the bottom carries vertical pressure and stretching `none` makes it linear in a, so
    // what remains is the 3-point rule on 0.1 m panels: relative error ~ (k h)^2 / 24 < 1e-3.
    EXPECT_NEAR(got / expected, 1.0, 1e-3) << "lambda/L = " << ratio;
  }
}

TEST(FloeHydrodynamics, DiffractionTermAddsAddedMassTimesWaterAcceleration) {
  const verification::BoxFloe b;
  const ice::FloeShape shape = box_shape(b);
  FloeState s;
  s.p[2] = shape.free_floating_centre_height_m(b.water_density_kg_m3);
  const double lambda = 20.0 * b.length_m, a = 0.01, k = 2.0 * M_PI / lambda;
  const hydro::SeaState sea = regular_wave(b, a, lambda);
  hydro::FloeHydroParams on = no_drag(0.5), off = on;
  off.diffraction = false;
  hydro::FloeHydrodynamics h_on(sea, on), h_off(sea, off);
  h_on.add_floe(geometry(shape));
  h_off.add_floe(geometry(shape));
  const double omega = std::sqrt(b.gravity_m_s2 * k);
  const double t = 0.3;  // arbitrary phase
  const Vec3 df = evaluate(h_on, t, s).f - evaluate(h_off, t, s).f;
  const hydro::PointKinematics pk = sea.kinematics_at(t, Vec3(0, 0, s.p[2]));
  const hydro::FloeAddedMass& am = h_on.added_mass(0);
  EXPECT_NEAR(df.x(), am.translation_kg.x() * pk.acceleration_m_s2.x(), 1e-9);
  EXPECT_NEAR(df.z(), am.translation_kg.z() * pk.acceleration_m_s2.z(), 1e-9);
  EXPECT_GT(std::abs(df.z()), 1e-3 * am.translation_kg.z() * omega * omega * a);
}

TEST(FloeAddedMass, ThinDiscValues) {
  hydro::FloeAddedMassParams p;
  p.free_surface_factor = 1.0;
  const double r = 3.0, rho = 1000.0, area = M_PI * r * r;
  const hydro::FloeAddedMass a = hydro::thin_floe_added_mass(area, 0.4, rho, p);
  EXPECT_NEAR(a.translation_kg.z(), 8.0 / 3.0 * rho * 27.0, 1e-9);              // Newman table 4.2
  EXPECT_NEAR(a.rotation_kg_m2.x(), 16.0 / 45.0 * rho * std::pow(r, 5), 1e-6);  // Newman table 4.2
  EXPECT_NEAR(a.translation_kg.x(), rho * M_PI * 0.16 * 6.0, 1e-9);
  EXPECT_EQ(a.rotation_kg_m2.z(), 0.0);
  p.free_surface_factor = 0.5;
  EXPECT_NEAR(hydro::thin_floe_added_mass(area, 0.4, rho, p).translation_kg.z(),
              0.5 * a.translation_kg.z(), 1e-9);
  p.enabled = false;
  EXPECT_EQ(hydro::thin_floe_added_mass(area, 0.4, rho, p).translation_kg.z(), 0.0);
  p.free_surface_factor = 2.0;
  EXPECT_THROW(p.validate(), core::InputError);
}

TEST(FloeHydrodynamics, MorisonDragInACurrent) {
  const verification::BoxFloe b{4.0, 2.0, 0.5};  // 4 m along x, 2 m along y
  const ice::FloeShape shape = box_shape(b);
  hydro::SeaEnvironment env = environment(b);
  env.current_m_s = Vec3(0.5, 0.0, 0.0);
  const hydro::SeaState sea(env);
  hydro::FloeHydroParams p;
  p.drag_coefficient = 1.2;
  p.skin_friction_coefficient = 0.005;
  p.vertical_drag_coefficient = 0.8;
  hydro::FloeHydrodynamics h(sea, p);
  h.add_floe(geometry(shape));
  FloeState s;
  s.p[2] = shape.free_floating_centre_height_m(b.water_density_kg_m3);
  s.v = {0.1, 0.0, -0.2};
  const WrenchOut w = evaluate(h, 0.0, s);
  const double rho = b.water_density_kg_m3, d = b.draught_m();
  // Flow along x meets the 2 m wide side: A_d = B d; skin friction on the bottom area.
  const double fx = 0.5 * rho * (1.2 * b.width_m * d + 0.005 * 8.0) * 0.4 * 0.4;
  EXPECT_NEAR(w.f.x(), fx, 1e-9 * fx);
  // Vertical: buoyancy plus bottom drag on the relative velocity +0.2.
  const double fz = b.mass_kg() * b.gravity_m_s2 + 0.5 * rho * 0.8 * 8.0 * 0.2 * 0.2;
  EXPECT_NEAR(w.f.z(), fz, 1e-9 * fz);
  // Flow along y meets the 4 m long side.
  env.current_m_s = Vec3(0.0, 0.5, 0.0);
  const hydro::SeaState sea_y(env);
  hydro::FloeHydrodynamics hy(sea_y, p);
  hy.add_floe(geometry(shape));
  s.v = {0.0, 0.0, 0.0};
  const double fy = 0.5 * rho * (1.2 * b.length_m * d + 0.005 * 8.0) * 0.25;
  EXPECT_NEAR(evaluate(hy, 0.0, s).f.y(), fy, 1e-9 * fy);
}

TEST(FloeHydrodynamics, InvalidParametersNameTheKey) {
  hydro::FloeHydroParams p;
  p.drag_coefficient = -1.0;
  try {
    p.validate();
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("drag_coefficient"), std::string::npos);
  }
}

}  // namespace
}  // namespace icesim
