// Issue 7's example scenario (scenarios/examples/pot_hauling.yaml): the crab vessel at 1.5 m/s
// hauls a six-pot string with its winch at 1.5 m/s. The first 40 s: the winch takes in the line
// at its set speed, nodes leave at the top, no mass is lost, the ship holds its speed, and the
// top tension is finite and carries the hanging line.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/tools/cli_harness.hpp"
#include "tools/results_file.hpp"

namespace icesim {
namespace {

using testing::example;
using testing::run_icesim;
using testing::scratch_dir;

TEST(PotHaulingExample, HaulsTheStringAtTheWinchSpeedBehindTheVesselAtOneAndAHalfMetresPerSecond) {
  const auto dir = scratch_dir("pot-hauling");
  const auto r = run_icesim("run " + example("examples/pot_hauling.yaml") + " --out " +
                                (dir / "out").string() + " --quiet --set simulation.duration=40",
                            dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const tools::ResultsFile f((dir / "out" / "results.h5").string());
  const auto t = f.read("/time").values;
  const auto length = f.read("/gear/unstretched_length").values;
  const auto nodes = f.read("/gear/node_count").values;
  const auto hauled = f.read("/gear/hauled_mass").values;
  const auto total = f.read("/gear/total_mass").values;
  const auto tension = f.read("/gear/top_tension").values;
  const auto speed = f.read("/ship/speed").values;
  ASSERT_GT(t.size(), 300u);
  const std::size_t n = t.size() - 1;
  // The winch runs at a set 1.5 m/s from t = 0, and the unstretched length follows it to 2 %:
  // at each node removal the merged top segment keeps the lower segment's strain, so that the
  // tension does not jump (gear/winch.cpp), which moves the unstretched length by that segment's
  // stretch (measured 0.57 m over 60 m, 0.9 %).
  EXPECT_NEAR(length[0] - length[n], 1.5 * t[n], 0.02 * 1.5 * t[n]);
  // Ten 10 m segments' worth hauled: the node count falls by about that, never rises.
  EXPECT_LE(nodes[n], nodes[0] - 5);
  for (std::size_t i = 1; i <= n; ++i) EXPECT_LE(nodes[i], nodes[i - 1]);
  // No mass appears or disappears: hauled + in the water = the string's 540 kg (6 x 60 kg pots
  // and 360 m of 0.5 kg/m rope), to round-off.
  for (std::size_t i = 0; i <= n; ++i) EXPECT_NEAR(hauled[i] + total[i], 540.0, 1e-9);
  EXPECT_GT(hauled[n], 20.0);
  // The speed controller holds 1.5 m/s against resistance, waves and the line (2 % after 20 s).
  double mean = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i <= n; ++i)
    if (t[i] >= 20.0) {
      mean += speed[i];
      ++count;
    }
  EXPECT_NEAR(mean / static_cast<double>(count), 1.5, 0.03);
  // Tension: finite, never negative; on average at least the submerged weight of the ~100 m
  // riser (1.75 N/m) once the line has come tight (t > 20 s).
  double tmean = 0.0;
  count = 0;
  for (std::size_t i = 0; i <= n; ++i) {
    ASSERT_TRUE(std::isfinite(tension[i]));
    EXPECT_GE(tension[i], 0.0);
    if (t[i] >= 20.0) {
      tmean += tension[i];
      ++count;
    }
  }
  EXPECT_GT(tmean / static_cast<double>(count), 175.0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace icesim
