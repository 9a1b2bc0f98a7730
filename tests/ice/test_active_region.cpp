// The ice field's active region (ice/active_region.hpp, docs/floes.md): only the floes inside a
// rectangle that travels with the vessel are simulated; the others drift with the field.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/block_registry.hpp"
#include "core/errors.hpp"
#include "core/integrator.hpp"
#include "core/prescribed_motion_block.hpp"
#include "core/scenario.hpp"
#include "core/system.hpp"
#include "hydro/sea_state_reader.hpp"
#include "ice/active_region.hpp"
#include "ice/ice_field_block.hpp"
#include "ice/register_ice_blocks.hpp"
#include "tests/ice/box_floe_sim.hpp"
#include "tests/ice/ice_block_registry.hpp"

namespace icesim {
namespace {

core::BlockRegistry registry() { return ice_testing::ice_registry(); }

// The crab vessel's hull (bow at x = 31.12 m in its frame) pushed at 1.5 m/s by prescribed
// motion from x = -33 m into a 90 m x 40 m field of 10 m floes at 30 % in calm water, with heun
// at 10 ms (the crab scenario's integrator); `extra` adds keys to the ice block.
std::string hull_scenario(const std::string& extra) {
  return std::string(R"(simulation:
  duration: 10.0
  output_interval: 0.5
  seed: 1
  integrator: {method: heun, step: 0.01}
blocks:
  - type: prescribed_motion
    name: hull
    position: [-33.0, 0.0, 0.0]
    velocity: [1.5, 0.0, 0.0]
  - type: ice_field
    name: ice
    field:
      generate: {width: 90, length: 40, concentration: 0.3, floe_size: 10, size_spread: 0.2,
                 thickness: 0.5, thickness_spread: 0.2, offset: [0, -20]}
    panel_size: 0
    contact:
      ice_ice: {normal_stiffness: 1.0e7, normal_damping: 1.0e5, compressive_strength: 2.0e6,
                tangential_stiffness: 5.0e6, friction: 0.3}
      ice_hull: {normal_stiffness: 1.0e7, normal_damping: 1.0e5, compressive_strength: 2.0e6,
                 tangential_stiffness: 5.0e6, friction: 0.1}
    hull: {mesh: )") +
         ICESIM_SOURCE_DIR + R"(/scenarios/vessels/crab_vessel/hull.stl}
)" + extra +
         R"(connections:
  - {from: hull.pose, to: ice.hull_pose}
  - {from: hull.twist, to: ice.hull_twist}
)";
}

struct HullRun {
  std::vector<double> force;    // |hull force| at every accepted step (N)
  std::vector<double> active;   // active floes after every step
  std::size_t floes = 0;        // in the field
  std::size_t ever_active = 0;  // floes active at some step
  std::size_t restarts = 0;     // integrator restarts the selection asked for
};

// Steps the scenario as core::run_simulation does (commit, events, restart on a change).
HullRun run_hull(const std::string& extra) {
  const core::BlockRegistry reg = registry();
  core::Scenario sc = core::load_scenario_text(hull_scenario(extra), "active.yaml", {}, reg);
  core::System& sys = *sc.system;
  const auto& ice = dynamic_cast<const ice::IceFieldBlock&>(sys.block(sys.find("ice")));
  core::Integrator integrator(sys, sc.settings.integrator);
  std::vector<double> x(sys.state_size());
  sys.initial_state(x);
  sys.evaluate_outputs(0.0, x);  // the first evaluation selects the active floes
  integrator.start(0.0, x);
  HullRun r;
  r.floes = ice.floe_count();
  std::vector<char> seen(ice.floe_count(), 0);
  double t = 0.0;
  while (t < sc.settings.duration_s - 1e-9) {
    const double t_prev = t;
    t = integrator.step(1e300, x);
    sys.commit_step(t, t_prev, t - t_prev, x);
    r.force.push_back(ice.contact()->committed_output().hull_wrench[0].force.norm());
    if (sys.has_events()) {
      bool changed = false, resized = false;
      sys.after_step(t, t_prev, t - t_prev, x, changed, resized);
      if (changed) {
        integrator.start(t, x);
        ++r.restarts;
      }
    }
    r.active.push_back(static_cast<double>(ice.active_floe_count()));
    for (std::size_t i = 0; i < ice.floe_count(); ++i) seen[i] |= ice.is_active(i) ? 1 : 0;
  }
  r.ever_active = static_cast<std::size_t>(std::count(seen.begin(), seen.end(), 1));
  return r;
}

TEST(ActiveRegion, HullForceIsUnchangedWhenTheRegionHoldsTheDisturbedIce) {
  // In calm water at rest the floes outside the region stay where they are in the full run too
  // (generated without overlaps, nothing moves them until the hull's push reaches them). A
  // region reaching 30 m ahead of the bow and 25 m to each side holds every floe the hull
  // disturbs in these 10 s (about 15 m of ploughing: the struck floes are shed to the sides and
  // slowed by drag within a few metres), so the hull must see the same contacts: the same force
  // at every step, to round-off (the same pairs in the same order give the same sums; only the
  // dormant floes' far-away hydrostatic round-off differs).
  const HullRun full = run_hull("");
  const HullRun win =
      run_hull("    active_region: {x: [-40, 61], y: [-25, 25], update_interval: 0.5}\n");
  ASSERT_EQ(full.force.size(), win.force.size());
  double peak = 0.0, worst = 0.0;
  for (std::size_t k = 0; k < full.force.size(); ++k) {
    peak = std::max(peak, full.force[k]);
    worst = std::max(worst, std::abs(full.force[k] - win.force[k]));
  }
  ASSERT_GT(peak, 1e4);  // N: the bow struck floes
  EXPECT_LT(worst, 1e-9 * peak);
  // The region did restrict the simulation: it started with part of the field and advanced.
  EXPECT_EQ(full.ever_active, full.floes);
  EXPECT_LT(win.active.front(), 0.7 * static_cast<double>(win.floes));
  EXPECT_GT(win.active.back(), win.active.front());
  EXPECT_LT(win.ever_active, win.floes);
  EXPECT_GT(win.restarts, 0u);
  std::printf(
      "[ measured ] active region: %zu floes, %.0f active at start, %.0f at the end, %zu ever;"
      " largest force difference %.3g N of a %.3g N peak\n",
      win.floes, win.active.front(), win.active.back(), win.ever_active, worst, peak);
}

TEST(ActiveRegion, ATooSmallRegionChangesTheForce) {
  // The converse, so the test above can fail: a region that ends at the bow leaves the floes
  // ahead dormant until the bow is on them, and the hull meets a field that did not move aside.
  const HullRun full = run_hull("");
  const HullRun small =
      run_hull("    active_region: {x: [-40, 31], y: [-25, 25], update_interval: 0.5}\n");
  double worst = 0.0, peak = 0.0;
  for (std::size_t k = 0; k < full.force.size(); ++k) {
    peak = std::max(peak, full.force[k]);
    worst = std::max(worst, std::abs(full.force[k] - small.force[k]));
  }
  EXPECT_GT(worst, 1e-3 * peak);
}

// A 40 m x 40 m field drifting at (0.3, -0.2) m/s in calm water with no current, so the floes'
// drag slows them when they are simulated; the stand-in ship is at rest at the origin.
std::string drift_scenario(const std::string& region) {
  return R"(simulation:
  duration: 2.0
  output_interval: 0.5
  integrator: {method: rk4, step: 0.01}
environment: {}
blocks:
  - type: prescribed_motion
    name: ship
    position: [0, 0, 0]
  - type: ice_field
    name: ice
    field:
      generate: {width: 40, length: 40, concentration: 0.5, floe_size: 8, thickness: 0.5,
                 offset: [-20, -20], seed: 2}
    panel_size: 0
    drift_velocity: [0.3, -0.2]
)" + region +
         R"(connections:
  - {from: ship.pose, to: ice.hull_pose}
)";
}

TEST(ActiveRegion, DormantFloesDriftWithTheFieldUntouched) {
  const core::BlockRegistry reg = registry();
  for (const bool everything : {false, true}) {
    // Either a region far from the field (every floe dormant) or one holding all of it.
    const std::string region = everything ? "    active_region: {x: [-40, 40], y: [-40, 40]}\n"
                                          : "    active_region: {x: [500, 600], y: [-40, 40]}\n";
    core::Scenario sc = core::load_scenario_text(drift_scenario(region), "drift.yaml", {}, reg);
    core::System& sys = *sc.system;
    const std::size_t b = static_cast<std::size_t>(sys.find("ice"));
    const auto& ice = dynamic_cast<const ice::IceFieldBlock&>(sys.block(b));
    core::Integrator integrator(sys, sc.settings.integrator);
    std::vector<double> x(sys.state_size());
    sys.initial_state(x);
    const std::vector<double> x0 = x;
    sys.evaluate_outputs(0.0, x);
    integrator.start(0.0, x);
    double t = 0.0;
    while (t < 2.0 - 1e-9) t = integrator.step(1e300, x);
    EXPECT_EQ(ice.active_floe_count(), everything ? ice.floe_count() : 0u);
    const auto view = [&](const std::vector<double>& s) {
      return core::ConstStateView(std::span<const double>(s).subspan(sys.state_offset(b)),
                                  ice.state_segments());
    };
    const auto p = view(x)[ice.position_id()], p0 = view(x0)[ice.position_id()];
    const auto v = view(x)[ice.velocity_id()], v0 = view(x0)[ice.velocity_id()];
    double worst = 0.0, slowed = 0.0;
    for (std::size_t i = 0; i < ice.floe_count(); ++i) {
      // Dormant: x(t) = x0 + u_drift t exactly (to the integrator's round-off), states frozen.
      worst = std::max({worst, std::abs(p[3 * i] - (p0[3 * i] + 0.3 * t)),
                        std::abs(p[3 * i + 1] - (p0[3 * i + 1] - 0.2 * t)),
                        std::abs(p[3 * i + 2] - p0[3 * i + 2])});
      slowed = std::max(slowed, std::abs(v[3 * i] - v0[3 * i]));
    }
    if (everything) {
      EXPECT_GT(slowed, 1e-3);  // m/s: simulated floes feel the drag of the still water
    } else {
      EXPECT_LT(worst, 1e-12);
      EXPECT_EQ(slowed, 0.0);
    }
  }
}

TEST(ActiveRegion, AFloeEntersRidingTheWave) {
  // One 6 m square floe at x = 39 m in a deep-water Airy wave (a = 0.5 m, 60 m long) along +x,
  // drifting at 0.2 m/s along y; a stand-in ship at 5 m/s from x = 0 whose region reaches 20 m
  // ahead. The floe is dormant until the update after the region reaches it (t = 4 s; the
  // front passes it at 3.8 s) and enters at the update time t_e with the linear-wave state:
  // heave z0 + eta, eta = a cos(k x - w t_e), velocity (a w e^{k z} cos, 0.2, a w e^{k z} sin)
  // at the centre (Airy: e.g. Faltinsen 1990, table 2.1), level. Tolerance: round-off only,
  // the test reads the states right after the update.
  const verification::BoxFloe b{6.0, 6.0, 0.5};
  const double a = 0.5, lambda = 60.0;
  auto water = ice_testing::regular_wave(b, a, lambda);
  ice::IceFieldParams p = ice_testing::undamped(b);
  p.hydro.panel_size_m = 0.0;  // the floe's own mesh: only the entry state is tested
  p.drift_velocity_m_s = core::Vec3(0.0, 0.2, 0.0);
  p.active.enabled = true;
  p.active.box = {"active", -20.0, 20.0, -20.0, 20.0};
  p.active.update_interval_s = 1.0;
  core::System sys;
  core::PrescribedMotionBlock::Params mp;
  mp.velocity_m_s = core::Vec3(5.0, 0.0, 0.0);
  sys.add(std::make_unique<core::PrescribedMotionBlock>("ship", mp));
  auto& ice = dynamic_cast<ice::IceFieldBlock&>(sys.add(std::make_unique<ice::IceFieldBlock>(
      "ice", ice_testing::box_field(b, core::Vec2(39.0, 0.0)), p, water)));
  sys.connect("ship.pose", "ice.hull_pose");
  sys.finalize();
  core::IntegratorSettings is;
  is.method = "rk4";
  is.step_s = 0.01;
  core::Integrator integrator(sys, is);
  std::vector<double> x(sys.state_size());
  sys.initial_state(x);
  sys.evaluate_outputs(0.0, x);
  integrator.start(0.0, x);
  const std::size_t ib = static_cast<std::size_t>(sys.find("ice"));
  const auto view = [&] {
    return core::ConstStateView(std::span<const double>(x).subspan(sys.state_offset(ib)),
                                ice.state_segments());
  };
  const double z0 = view()[ice.position_id()][2];
  double t = 0.0, t_enter = -1.0;
  while (t < 6.0 - 1e-9 && t_enter < 0.0) {
    const double t_prev = t;
    t = integrator.step(1e300, x);
    bool changed = false, resized = false;
    sys.after_step(t, t_prev, t - t_prev, x, changed, resized);
    if (ice.is_active(0)) t_enter = t;
    if (changed) integrator.start(t, x);
  }
  // Region front x_ship + 20 = 5 t + 20 passes the centre (39 m, no drift along x) at 3.8 s.
  ASSERT_NEAR(t_enter, 4.0, 1e-9);
  const auto pos = view()[ice.position_id()], v = view()[ice.velocity_id()];
  const auto q = view()[ice.orientation_id()];
  const double k = 2.0 * M_PI / lambda, w = std::sqrt(b.gravity_m_s2 * k);
  const double phase = k * 39.0 - w * t_enter, eta = a * std::cos(phase);
  EXPECT_NEAR(pos[0], 39.0, 1e-9);  // dormant: carried by the drift only, along y
  EXPECT_NEAR(pos[1], 0.2 * t_enter, 1e-9);
  EXPECT_NEAR(pos[2], z0 + eta, 1e-12);
  const double decay = a * w * std::exp(k * pos[2]);
  EXPECT_NEAR(v[0], decay * std::cos(phase), 1e-9);
  EXPECT_NEAR(v[1], 0.2, 1e-12);
  EXPECT_NEAR(v[2], decay * std::sin(phase), 1e-9);
  EXPECT_NEAR(q[0], 1.0, 1e-12);

  // start_with_the_water gives every floe that state at t = 0.
  ice::IceFieldParams p0 = ice_testing::undamped(b);
  p0.hydro.panel_size_m = 0.0;
  p0.start_with_the_water = true;
  const ice::IceFieldBlock at_start("ice", ice_testing::box_field(b, core::Vec2(39.0, 0.0)), p0,
                                    water);
  std::vector<double> x0(at_start.state_size());
  at_start.initial_state(core::StateView(x0, at_start.state_segments()));
  const auto s0 = core::ConstStateView(x0, at_start.state_segments());
  const double eta0 = a * std::cos(k * 39.0);
  EXPECT_NEAR(s0[at_start.position_id()][2], z0 + eta0, 1e-12);
  EXPECT_NEAR(s0[at_start.velocity_id()][0], a * w * std::exp(k * (z0 + eta0)) * std::cos(k * 39.0),
              1e-12);
}

TEST(ActiveRegion, BadRegionNamesTheKey) {
  const core::BlockRegistry reg = registry();
  const auto error = [&](const std::string& region) {
    try {
      core::load_scenario_text(drift_scenario(region), "drift.yaml", {}, reg);
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("    active_region: {x: [40, -40], y: [-40, 40]}\n").find("active_region.x"),
            std::string::npos);
  EXPECT_NE(error("    active_region: {x: [-40, 40], y: [-40, 40], update_interval: 0}\n")
                .find("active_region.update_interval"),
            std::string::npos);
}

}  // namespace
}  // namespace icesim
