// Contact through the framework: the ice-field block in a core::System stepped by core::Integrator
// with commit_step after every accepted step (the run_simulation protocol), and a scenario loaded
// from inline YAML with a kinematic hull (prescribed_motion) pushed through a generated field.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "core/block_registry.hpp"
#include "core/integrator.hpp"
#include "core/prescribed_motion_block.hpp"
#include "core/scenario.hpp"
#include "core/simulation.hpp"
#include "core/system.hpp"
#include "core/triangle_mesh.hpp"
#include "hydro/sea_state.hpp"
#include "hydro/sea_state_reader.hpp"
#include "ice/ice_field_block.hpp"
#include "ice/register_ice_blocks.hpp"
#include "tests/ice/ice_block_registry.hpp"

namespace icesim {
namespace {

using core::Vec2;
using core::Vec3;

constexpr double kRhoIce = 900.0, kRhoWater = 1025.0, kG = 9.80665;

// Calm deep water.
std::shared_ptr<const core::WaterKinematics> calm_water() {
  hydro::SeaEnvironment env;
  env.density_kg_m3 = kRhoWater;
  env.gravity_m_s2 = kG;
  env.stretching = hydro::Stretching::none;
  return std::make_shared<hydro::SeaState>(env);
}

// Floe hydrodynamics that cannot act horizontally: no drag of any kind and no added mass, so
// in calm water only the hydrostatic pressure acts, whose horizontal resultant on a level
// vertical-sided floe is zero (round-off only).
ice::IceFieldParams no_horizontal_hydro(double k, double c) {
  ice::IceFieldParams p;
  p.density_kg_m3 = kRhoIce;
  p.hydro.drag_coefficient = p.hydro.vertical_drag_coefficient = p.hydro.skin_friction_coefficient =
      0.0;
  p.hydro.added_mass.enabled = false;
  p.hydro.panel_size_m = 0.0;
  p.contact_enabled = true;
  ice::ViscoelasticPlasticParams vp;
  vp.normal_stiffness_n_m = k;
  vp.normal_damping_n_s_m = c;
  vp.compressive_strength_pa = 1e12;  // no plastic cap
  vp.tangential_stiffness_n_m = 5e6;
  vp.friction = 0.3;
  p.contact.ice_ice = ice::ViscoelasticPlasticLaw{vp};
  p.contact.ice_hull = ice::ViscoelasticPlasticLaw{vp};
  return p;
}

std::vector<Vec2> rect(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// The block in a System, fixed-step RK4, commit after each accepted step as run_simulation does.
struct FieldRun {
  core::System system;
  ice::IceFieldBlock* block = nullptr;
  std::vector<double> x;
  std::unique_ptr<core::Integrator> integrator;
  double t = 0.0, dt = 0.0;

  FieldRun(const ice::FloeField& field, const ice::IceFieldParams& p, double step_s) : dt(step_s) {
    auto b = std::make_unique<ice::IceFieldBlock>("ice", field, p, calm_water());
    block = b.get();
    system.add(std::move(b));
    system.finalize();
    x.resize(system.state_size());
    system.initial_state(x);
    core::IntegratorSettings s;
    s.method = "rk4";
    s.step_s = step_s;
    integrator = std::make_unique<core::Integrator>(system, s);
  }
  std::span<double> segment(core::StateId id) {
    return core::StateView(x, block->state_segments())[id];
  }
  core::ConstStateView view() const { return core::ConstStateView(x, block->state_segments()); }
  void start() { integrator->start(t, x); }
  void step() {
    const double t_prev = t;
    t = integrator->step(1e300, x);
    system.commit_step(t, t_prev, t - t_prev, x);
  }
};

// Restitution of the non-attractive linear spring-dashpot (Schwager & Poeschel 2007, Phys. Rev.
// E 75:051304, eq. 26): the contact ends when k d + c d' reaches zero, before d does.
double restitution_non_attractive(double zeta) {
  const double s = std::sqrt(1.0 - zeta * zeta);
  return std::exp(-(zeta / s) * (M_PI - std::atan(2.0 * zeta * s / (1.0 - 2.0 * zeta * zeta))));
}

TEST(IceFieldContact, HeadOnCollisionInCalmWaterGivesLinearSpringDashpotRestitution) {
  // Two 4 m x 4 m x 1 m floes floating at their draught, faces 0.05 m apart, closing at 1 m/s
  // along x. The contact point lies on the line of centres at mid-thickness, level with both
  // centres of mass: no moment, so the collision is one-dimensional with m* = m / 2.
  const double t_ice = 1.0, m = kRhoIce * 4 * 4 * t_ice, m_eff = 0.5 * m;
  const double k = 1e7, zeta = 0.1, c = 2.0 * zeta * std::sqrt(k * m_eff);
  ice::FloeField field;
  field.add_floe(rect(-4.05, -2, -0.05, 2), t_ice);
  field.add_floe(rect(0.0, -2, 4.0, 2), t_ice);
  // Contact lasts pi / w = 0.084 s from t = 0.05 s; 0.2 s in steps of 1e-4 s.
  FieldRun run(field, no_horizontal_hydro(k, c), 1e-4);
  ASSERT_GT(run.block->stable_step_limit(), run.dt);
  const double va = 0.6, vb = -0.4;
  auto v = run.segment(run.block->velocity_id());
  v[0] = va;
  v[3] = vb;
  const double p0 = m * (va + vb);
  run.start();
  double worst_dp = 0.0;
  long contact_steps = 0;
  for (int i = 0; i < 2000; ++i) {
    run.step();
    const auto vv = run.view()[run.block->velocity_id()];
    worst_dp = std::max(worst_dp, std::abs(m * (vv[0] + vv[3]) - p0));
    contact_steps += static_cast<long>(run.block->contact()->committed_output().floe_floe_contacts);
  }
  const auto vv = run.view()[run.block->velocity_id()];
  const double e = (vv[3] - vv[0]) / (va - vb);
  const double expected = restitution_non_attractive(zeta);  // 0.7441
  ASSERT_GT(contact_steps, 700);                             // resolved over many steps
  EXPECT_EQ(run.block->contact()->committed_output().floe_floe_contacts, 0u);  // apart again
  // The damping force jumps to c v at first touch; a fixed step misplaces that onset by up to one
  // step: an impulse error of at most c v dt = 5.4 N s against m* (1 + e) v = 1.26e4 N s, 4e-4.
  EXPECT_NEAR(e, expected, 1e-3) << "measured " << e << ", analytic " << expected;
  // Equal and opposite contact forces; the hydrostatic pressure has no horizontal resultant on a
  // level box (its opposite faces cancel to round-off, ~1e-16 of rho g A t = 4e4 N). Momentum
  // |p| ~ 2.9e3 N s is conserved to round-off.
  EXPECT_LT(worst_dp, 1e-8);
  // No pitch or lateral motion from the contact.
  const auto w = run.view()[run.block->angular_velocity_id()];
  for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(w[i]), 1e-9);
  std::printf("[ measured ] block head-on: e = %.6f, analytic %.6f, |dp| max %.3g N s\n", e,
              expected, worst_dp);
}

TEST(IceFieldContact, PackedFieldAtRestInCalmWaterStaysAtRest) {
  // A 2 x 2 block of 5 m x 5 m x 0.5 m floes sharing their side faces (gaps zero), floating at
  // rest at their draught, contact on with rotation free: 5000 RK4 steps of 5 ms (25 s; the
  // 1e5-step rest test is the dry stack in test_contact_verification.cpp). The
  // shared faces touch at zero depth, which is no contact (depth must be positive) or a
  // round-off overlap of 1e-15 m, i.e. 1e-8 N. Nothing may creep, tip or gain energy.
  ice::FloeField field;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      field.add_floe(rect(5.0 * i, 5.0 * j, 5.0 * i + 5, 5.0 * j + 5), 0.5);
  FieldRun run(field, no_horizontal_hydro(1e7, 1e5), 5e-3);
  ASSERT_GT(run.block->stable_step_limit(), run.dt);
  const std::vector<double> x0 = run.x;
  run.start();
  double max_ke = 0.0, max_drift = 0.0;
  for (int s = 0; s < 5000; ++s) {
    run.step();
    if (s % 50 != 0) continue;
    for (std::size_t i = 0; i < 4; ++i)
      max_ke = std::max(max_ke, run.block->kinetic_energy_j(run.view(), i));
  }
  for (std::size_t i = 0; i < run.x.size(); ++i)
    max_drift = std::max(max_drift, std::abs(run.x[i] - x0[i]));
  // The floating equilibrium holds to the hydrostatics' round-off (BoxFloatsAtRest: 1e-9 m).
  EXPECT_LT(max_drift, 1e-9);
  EXPECT_LT(max_ke, 1e-12);
  std::printf("[ measured ] packed field at rest: drift %.3g, kinetic max %.3g J\n", max_drift,
              max_ke);
}

core::BlockRegistry registry() { return ice_testing::ice_registry(); }

TEST(IceFieldContact, HullPushedThroughFieldHasZeroForceBeforeFirstContact) {
  // The crab vessel hull (60 m, bow at x = 31.12 m in its frame) driven at 1.5 m/s by
  // prescribed_motion from x = -33 m, so its bow starts 1.88 m behind the field's edge at x = 0:
  // a 40 m x 30 m field of 10 m floes at 70 %, at rest, generated with gaps so no floe touches
  // another. The ice force must be exactly zero until the bow reaches the first floe (no earlier
  // than 1.88 / 1.5 = 1.25 s), then persist while the hull ploughs on.
  const std::string yaml = std::string(R"(simulation:
  duration: 6.0
  output_interval: 0.5
  seed: 3
  integrator: {method: rk4, step: 0.01}
blocks:
  - type: prescribed_motion
    name: hull
    position: [-33.0, 0.0, 0.0]
    velocity: [1.5, 0.0, 0.0]
  - type: ice_field
    name: ice
    field:
      generate: {width: 40, length: 30, concentration: 0.7, floe_size: 10, thickness: 0.5,
                 offset: [0, -15]}
    panel_size: 0
    contact:
      ice_ice: {normal_stiffness: 1.0e7, normal_damping: 1.0e5}
      ice_hull: {normal_stiffness: 1.0e7, normal_damping: 1.0e5}
    hull: {mesh: )") + ICESIM_SOURCE_DIR +
                           R"(/scenarios/vessels/crab_vessel/hull.stl}
connections:
  - {from: hull.pose, to: ice.hull_pose}
  - {from: hull.twist, to: ice.hull_twist}
)";
  const core::BlockRegistry reg = registry();
  core::Scenario sc = core::load_scenario_text(yaml, "hull.yaml", {}, reg);
  core::System& sys = *sc.system;
  const auto& ice_block = dynamic_cast<const ice::IceFieldBlock&>(sys.block(sys.find("ice")));
  // Field edge and first-contact bound from the geometry.
  double field_min_x = 1e300;
  for (std::size_t i = 0; i < ice_block.floe_count(); ++i)
    for (const Vec2& v : ice_block.shape(i).outline_m())
      field_min_x = std::min(field_min_x, v.x() + ice_block.shape(i).outline_centroid_m().x());
  ASSERT_GT(field_min_x, -1e-9);
  const double t_bound = (field_min_x - (31.12 - 33.0)) / 1.5 - 0.01;
  core::Integrator integrator(sys, sc.settings.integrator);
  std::vector<double> x(sys.state_size());
  sys.initial_state(x);
  integrator.start(0.0, x);
  double t = 0.0, first = -1.0, max_before = 0.0, peak = 0.0, impulse_x = 0.0;
  long after = 0, nonzero_after = 0;
  while (t < sc.settings.duration_s - 1e-9) {
    const double t_prev = t;
    t = integrator.step(1e300, x);
    sys.commit_step(t, t_prev, t - t_prev, x);
    const ice::ContactOutput& o = ice_block.contact()->committed_output();
    const double f = o.hull_wrench[0].force.norm();
    ASSERT_TRUE(std::isfinite(f));
    if (first < 0.0 && f > 0.0) first = t;
    if (first < 0.0) max_before = std::max(max_before, f);
    if (first >= 0.0) {
      ++after;
      nonzero_after += f > 0.0 ? 1 : 0;
      peak = std::max(peak, f);
      impulse_x += o.hull_wrench[0].force.x() * (t - t_prev);
    }
  }
  ASSERT_GT(first, 0.0) << "the hull never touched the ice";
  EXPECT_EQ(max_before, 0.0);
  EXPECT_GE(first, t_bound);
  EXPECT_GT(peak, 1e3);  // N: a 10 m floe pushed by the bow
  // Ploughing through 70 % ice: the bow pushes floe after floe; a struck floe is knocked ahead
  // faster than the hull and the bow loses it for a while, so contact is intermittent, but it
  // recurs and the ice resists the motion (the impulse on the hull points backwards).
  EXPECT_GT(nonzero_after, after / 5);
  EXPECT_LT(impulse_x, 0.0);
  std::printf(
      "[ measured ] hull: first contact %.2f s (bound %.2f s), peak %.4g N, in contact "
      "%ld of %ld steps after, impulse x %.4g N s\n",
      first, t_bound, peak, nonzero_after, after, impulse_x);
}

TEST(IceFieldContact, ShippedHullThroughIceExampleLoadsAndRuns) {
  const core::BlockRegistry reg = registry();
  core::Scenario sc = core::load_scenario(
      std::string(ICESIM_SOURCE_DIR) + "/scenarios/examples/hull_through_ice.yaml",
      {"simulation.duration=0.5"}, reg);
  const core::RunSummary r = core::run_simulation(*sc.system, sc.settings, nullptr, nullptr);
  EXPECT_FALSE(r.stopped_early) << r.stop_message;
  EXPECT_NEAR(r.end_time_s, 0.5, 1e-12);
  const auto& ice_block =
      dynamic_cast<const ice::IceFieldBlock&>(sc.system->block(sc.system->find("ice")));
  EXPECT_GT(ice_block.floe_count(), 20u);
  EXPECT_EQ(ice_block.contact()->hull(0).triangle_count(), 1352u);
  // The bow starts 1.9 m behind the field: no ice load in the first 0.5 s.
  EXPECT_EQ(ice_block.contact()->committed_output().hull_wrench[0].force.norm(), 0.0);
}

TEST(PrescribedMotion, PoseAndTwistAreClosedFormInTime) {
  core::PrescribedMotionBlock::Params p;
  p.position_m = Vec3(1, 2, 3);
  p.velocity_m_s = Vec3(1.5, -0.5, 0.0);
  p.yaw_rate_rad_s = 0.1;
  const core::PrescribedMotionBlock b("hull", p);
  const core::Pose pose = b.pose_at(2.0);
  EXPECT_LT((pose.position - Vec3(4, 1, 3)).norm(), 1e-15);
  EXPECT_NEAR(pose.orientation.angularDistance(core::Quat::Identity()), 0.2, 1e-14);
  EXPECT_NEAR((pose.orientation * Vec3::UnitX()).y(), std::sin(0.2), 1e-15);
  EXPECT_EQ(b.twist().linear, p.velocity_m_s);
  EXPECT_EQ(b.twist().angular, Vec3(0, 0, 0.1));
}

}  // namespace
}  // namespace icesim
