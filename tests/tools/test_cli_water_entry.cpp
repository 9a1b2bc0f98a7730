// icesim water-entry: the gear's water-entry distribution in the vessel frame, end to end.
#include <gtest/gtest.h>

#include <fstream>

#include "tests/tools/cli_harness.hpp"
#include "tools/json_value.hpp"

namespace icesim {
namespace {

using testing::run_icesim;
using testing::scratch_dir;

// A body yawed 90 deg (its x axis along global +y) carries a line from its point (0, -3, 2) to an
// anchor 10 m further along its x axis and 10 m lower: global (3, 0, 2) to (3, 10, -8). The line
// is pretensioned to 1 % strain (T = 1e4 N) and weighs 1 N/m, so it sags by w L^2 / (8 T) = 2.5 mm
// and crosses z = 0 at 2 m along the body's x axis from the tip: (2, 0) from the crane tip, (2, -3)
// in the body frame, whichever way the body points.
const char* kScenario = R"(simulation:
  duration: 0.2
  output_interval: 0.01
  integrator: {method: rk4, step: 0.0002}
environment: {}
blocks:
  - type: rigid_body
    name: boat
    mass: 1.0e9
    inertia: [1.0e10, 1.0e10, 1.0e10]
    orientation: [0, 0, 90]
  - type: cable
    name: line
    sections:
      - {segments: 14, segment_length: 1.0, mass_per_length: 0.1, diameter: 0.005, ea: 1.0e6}
    top: {end: attached, attachment_point: [0, -3, 2], position: [3, 0, 2]}
    bottom: {end: fixed, position: [3, 10, -8]}
connections:
  - {from: boat.pose, to: line.top_pose}
  - {from: boat.twist, to: line.top_twist}
)";

TEST(CliWaterEntry, RectangleOfAStraightLineInTheVesselFrame) {
  const auto dir = scratch_dir("water-entry");
  std::ofstream(dir / "line.yaml") << kScenario;
  const auto run = run_icesim(
      "run " + (dir / "line.yaml").string() + " --out " + (dir / "out").string() + " --quiet", dir);
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string results = (dir / "out" / "results.h5").string();
  const auto r = run_icesim("water-entry " + results + " --json", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const tools::JsonValue j = tools::parse_json(r.out);
  EXPECT_EQ(j.find("cable")->text, "line");
  EXPECT_EQ(j.find("vessel")->text, "boat");
  EXPECT_EQ(j.find("samples")->number, 21.0);
  // Sag and the line's 1 % stretch move the crossing by millimetres; the 200-bin rectangle is
  // exact to one bin of the (tiny) extent.
  EXPECT_NEAR(j.find("tip_x_min")->number, 2.0, 0.02);
  EXPECT_NEAR(j.find("tip_x_max")->number, 2.0, 0.02);
  EXPECT_NEAR(j.find("tip_y_min")->number, 0.0, 0.02);
  EXPECT_NEAR(j.find("vessel_x_min")->number, 2.0, 0.02);
  EXPECT_NEAR(j.find("vessel_y_max")->number, -3.0, 0.02);
  EXPECT_GE(j.find("inside")->number, 0.95 * 21.0);
  // The text form prints the region line for the scenario.
  const auto text = run_icesim("water-entry " + results + " --fraction 0.9", dir);
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("{name: critical, x: [2."), std::string::npos) << text.out;
  // Bad input: exit 2 with the reason.
  EXPECT_EQ(run_icesim("water-entry " + results + " --fraction 2", dir).status, 2);
  const auto missing = run_icesim("water-entry " + results + " --cable rope", dir);
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("no cable block named 'rope'"), std::string::npos) << missing.err;
  EXPECT_EQ(run_icesim("water-entry " + (dir / "nothing.h5").string(), dir).status, 2);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace icesim
