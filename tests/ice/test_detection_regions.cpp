// Detection regions (ice/detection_regions): floe counts in rectangles that travel with a vessel.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/block_registry.hpp"
#include "core/errors.hpp"
#include "core/scenario.hpp"
#include "core/simulation.hpp"
#include "core/system.hpp"
#include "hydro/sea_state_reader.hpp"
#include "ice/detection_regions.hpp"
#include "ice/ice_field_block.hpp"
#include "ice/register_ice_blocks.hpp"
#include "tests/ice/ice_block_registry.hpp"

namespace icesim {
namespace {

core::Pose vessel_at(double x, double y, double yaw_deg) {
  core::Pose p;
  p.position = core::Vec3(x, y, 0.0);
  p.orientation = core::Quat(Eigen::AngleAxisd(yaw_deg * M_PI / 180.0, core::Vec3::UnitZ()));
  return p;
}

TEST(DetectionRegions, CountsFloeCentresInTheVesselFrame) {
  // Starboard region of a 60 m ship: x in [-30, 30], y in [-20, 0] (y to port).
  const std::vector<ice::DetectionRegion> regions = {{"starboard", -30, 30, -20, 0},
                                                     {"critical", -10, 10, -12, -6}};
  // Vessel at (100, 50) heading 90 deg (bow along global +y): body +x = global +y and body
  // starboard (-y) = global +x. Body point (xb, yb) sits at global (100 - yb, 50 + xb).
  const core::Pose v = vessel_at(100.0, 50.0, 90.0);
  const std::vector<double> pos = {
      100.0 + 5.0,   50.0 + 0.0,   0.0,  // body (0, -5): starboard only
      100.0 + 8.0,   50.0 + 2.0,   0.0,  // body (2, -8): starboard and critical
      100.0 - 5.0,   50.0 + 0.0,   0.0,  // body (0, 5): port side, in neither
      100.0 + 10.0,  50.0 + 40.0,  0.0,  // body (40, -10): ahead of the ship, in neither
      100.0 + 19.99, 50.0 - 29.99, 0.0,  // body (-29.99, -19.99): just inside the corner
  };
  std::vector<double> counts(2, -1.0);
  ice::count_floes_in_regions(regions, v, pos, counts);
  EXPECT_EQ(counts[0], 3.0);
  EXPECT_EQ(counts[1], 1.0);
  // Roll and pitch of the vessel do not move the regions: only the yaw counts.
  core::Pose rolled = v;
  // z-y-x Euler angles (yaw, pitch, roll): the yaw is that of the projected body x axis.
  rolled.orientation = rolled.orientation *
                       core::Quat(Eigen::AngleAxisd(-0.2, core::Vec3::UnitY())) *
                       core::Quat(Eigen::AngleAxisd(0.3, core::Vec3::UnitX()));
  std::vector<double> counts_rolled(2, -1.0);
  ice::count_floes_in_regions(regions, rolled, pos, counts_rolled);
  EXPECT_EQ(counts_rolled, counts);
}

TEST(DetectionRegions, HorizontalYawIgnoresRollAndPitch) {
  const core::Quat q = core::Quat(Eigen::AngleAxisd(0.7, core::Vec3::UnitZ())) *
                       core::Quat(Eigen::AngleAxisd(0.1, core::Vec3::UnitY())) *
                       core::Quat(Eigen::AngleAxisd(0.4, core::Vec3::UnitX()));
  EXPECT_NEAR(ice::horizontal_yaw_rad(q), 0.7, 1e-12);
}

core::BlockRegistry registry() { return ice_testing::ice_registry(); }

// A vessel stand-in (a rigid body moving at 2 m/s along +x) carries the regions across a field;
// the outputs must equal a direct count of the floe centres at every output time.
const char* kScenario = R"(simulation:
  duration: 6
  output_interval: 1
  integrator: {method: rk4, step: 0.05}
environment: {}
blocks:
  - type: rigid_body
    name: ship
    mass: 1.0e6
    inertia: [1.0e7, 1.0e8, 1.0e8]
    position: [-10, 0, 0]
    velocity: [2, 0, 0]
  - type: ice_field
    name: ice
    field:
      generate: {width: 40, length: 40, concentration: 0.5, floe_size: 6, thickness: 0.4,
                 offset: [0, -20], seed: 4}
    regions:
      - {name: starboard, x: [-15, 15], y: [-20, 0]}
      - {name: critical, x: [-5, 5], y: [-12, -4]}
connections:
  - {from: ship.pose, to: ice.hull_pose}
)";

double output_value(const core::System& sys, std::size_t block, const std::string& name) {
  for (const core::PortInfo& p : sys.block(block).output_ports())
    if (p.name == name) return sys.outputs_of(block)[p.offset];
  ADD_FAILURE() << "no output " << name;
  return -1.0;
}

TEST(DetectionRegions, IceFieldBlockOutputsTheCountsAlongTheRun) {
  const core::BlockRegistry reg = registry();
  core::Scenario sc = core::load_scenario_text(kScenario, "regions.yaml", {}, reg);
  core::System& sys = *sc.system;
  const std::size_t ice_index = static_cast<std::size_t>(sys.find("ice"));
  const auto& ice = dynamic_cast<const ice::IceFieldBlock&>(sys.block(ice_index));
  ASSERT_EQ(ice.params().regions.size(), 2u);
  std::vector<double> x(sys.state_size());
  sys.initial_state(x);
  const std::size_t ship = static_cast<std::size_t>(sys.find("ship"));
  double seen_starboard = 0.0, seen_critical = 0.0;
  for (double ship_x = -40.0; ship_x <= 60.0; ship_x += 5.0) {
    // Move the stand-in vessel by its position state; the floes stay where they were generated.
    x[sys.state_offset(ship)] = ship_x;
    sys.evaluate_outputs(0.0, x);
    const auto pos =
        core::ConstStateView(std::span<const double>(x).subspan(sys.state_offset(ice_index)),
                             ice.state_segments())[ice.position_id()];
    double direct_sb = 0.0, direct_cr = 0.0;
    for (std::size_t i = 0; i < ice.floe_count(); ++i) {
      const double bx = pos[3 * i] - ship_x, by = pos[3 * i + 1];
      direct_sb += (bx >= -15 && bx <= 15 && by >= -20 && by <= 0) ? 1.0 : 0.0;
      direct_cr += (bx >= -5 && bx <= 5 && by >= -12 && by <= -4) ? 1.0 : 0.0;
    }
    EXPECT_EQ(output_value(sys, ice_index, "floes_in_starboard"), direct_sb) << ship_x;
    EXPECT_EQ(output_value(sys, ice_index, "floes_in_critical"), direct_cr) << ship_x;
    seen_starboard += direct_sb;
    seen_critical += direct_cr;
  }
  // The sweep of positions crossed the field: both regions saw floes, and were empty off it.
  EXPECT_GT(seen_starboard, 10.0);
  EXPECT_GT(seen_critical, 0.0);
  // The scenario also runs end to end with the regions recorded.
  const core::RunSummary r = core::run_simulation(sys, sc.settings, nullptr, nullptr);
  EXPECT_FALSE(r.stopped_early) << r.stop_message;
}

TEST(DetectionRegions, BadRegionsNameTheKey) {
  const core::BlockRegistry reg = registry();
  const auto error = [&](const std::string& from, const std::string& to) {
    std::string text = kScenario;
    text.replace(text.find(from), from.size(), to);
    try {
      core::load_scenario_text(text, "regions.yaml", {}, reg);
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("x: [-15, 15]", "x: [15, -15]").find("regions[0].x"), std::string::npos);
  EXPECT_NE(error("name: critical", "name: starboard").find("regions[1].name"), std::string::npos);
  EXPECT_NE(error("name: critical", "name: crit ical").find("regions[1].name"), std::string::npos);
}

}  // namespace
}  // namespace icesim

namespace icesim {
namespace {

TEST(DetectionRegions, RunStopsOnceTheStopRegionsAreEmpty) {
  // The stand-in ship passes the field at 20 m/s: the region ahead of it (`approach`) and the
  // starboard region empty once the ship's aft edge of the starboard region (x - 15) has passed
  // the field's last floe centre (x < 40), i.e. at about t = (40 + 15 + 10) / 20 = 3.25 s.
  std::string text = kScenario;
  text.replace(text.find("velocity: [2, 0, 0]"), 19, "velocity: [20, 0, 0]");
  text.replace(text.find("      - {name: critical"), 0,
               "      - {name: approach, x: [15, 500], y: [-20, 0]}\n");
  text.replace(text.find("connections:"), 0,
               "    stop_when_empty: {regions: [approach, starboard], after: 0.5}\n");
  const core::BlockRegistry reg = registry();
  core::Scenario sc = core::load_scenario_text(text, "regions.yaml", {}, reg);
  const core::RunSummary r = core::run_simulation(*sc.system, sc.settings, nullptr, nullptr);
  EXPECT_TRUE(r.stopped_early);
  EXPECT_NE(r.stop_message.find("field has passed"), std::string::npos) << r.stop_message;
  EXPECT_GT(r.end_time_s, 2.0);
  EXPECT_LT(r.end_time_s, 3.6);
  // An unknown region name is refused with the key.
  std::string bad = text;
  bad.replace(bad.find("regions: [approach, starboard]"), 30, "regions: [approach, port]");
  try {
    core::load_scenario_text(bad, "regions.yaml", {}, reg);
    ADD_FAILURE() << "expected an InputError";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("stop_when_empty.regions"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace icesim
