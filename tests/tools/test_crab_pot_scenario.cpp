// The product's main job (issue 8): the crab-pot retrieval scenario, its no-ice twin for the
// water-entry distribution, the sweep over it, and the quick start that points at it.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <yaml-cpp/yaml.h>

#include <string>

#include "tests/tools/cli_harness.hpp"

namespace icesim {
namespace {

using testing::example;
using testing::run_icesim;
using testing::scratch_dir;

YAML::Node block(const YAML::Node& scenario, const std::string& name) {
  for (const YAML::Node& b : scenario["blocks"])
    if (b["name"] && b["name"].as<std::string>() == name) return b;
  ADD_FAILURE() << "no block " << name;
  return YAML::Node();
}

std::string text(const YAML::Node& n) {
  YAML::Emitter e;
  e << n;
  return e.c_str();
}

TEST(CrabPotScenario, NoIceTwinHasTheSameShipGearSeaAndSettings) {
  const YAML::Node with = YAML::LoadFile(example("crab_pot_retrieval.yaml"));
  const YAML::Node without = YAML::LoadFile(example("crab_pot_water_entry.yaml"));
  EXPECT_EQ(text(with["simulation"]), text(without["simulation"]));
  EXPECT_EQ(text(with["environment"]), text(without["environment"]));
  EXPECT_EQ(text(block(with, "ship")), text(block(without, "ship")));
  EXPECT_EQ(text(block(with, "gear")), text(block(without, "gear")));
  EXPECT_EQ(without["blocks"].size(), 2u);
}

TEST(CrabPotScenario, QuickStartPointsAtIt) {
  const YAML::Node q = YAML::LoadFile(example("quickstart.yaml"));
  EXPECT_EQ(q["use"].as<std::string>(), "crab_pot_retrieval.yaml");
}

TEST(CrabPotScenario, ShortRunRecordsWhatTheStatisticsNeed) {
  const auto dir = scratch_dir("crab-pot");
  // The first seconds: the ship reaches the field's edge; every recorded series is there.
  const auto r =
      run_icesim("run " + example("crab_pot_retrieval.yaml") + " --out " + (dir / "out").string() +
                     " --quiet --set simulation.duration=1 --set "
                     "blocks.ice.field.generate.width=80",
                 dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string file = (dir / "out" / "results.h5").string();
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  for (const char* d :
       {"/ice/hull_wrench_force", "/ice/hull_wrench_moment", "/ice/floes_in_starboard",
        "/ice/floes_in_critical", "/ice/contact_count", "/ship/pose_position", "/ship/speed",
        "/ship/euler_angles", "/ship/wave_elevation", "/gear/top_tension", "/gear/water_entry"})
    EXPECT_GT(H5Lexists(f, d, H5P_DEFAULT), 0) << d;
  EXPECT_EQ(H5Lexists(f, "/ice/state", H5P_DEFAULT), 0);  // record_states: false
  H5Fclose(f);
  const auto stats = run_icesim("stats " + file + " --json", dir);
  EXPECT_EQ(stats.status, 0) << stats.err;
  EXPECT_NE(stats.out.find("\"significant_force_n\""), std::string::npos) << stats.out;
  std::filesystem::remove_all(dir);
}

TEST(CrabPotScenario, SweepListsTheStudysSeventyTwoCases) {
  const auto dir = scratch_dir("crab-sweep");
  const auto r = run_icesim("sweep " + example("crab_pot_sweep.yaml") + " --list", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  std::size_t lines = 0;
  for (char c : r.out) lines += c == '\n';
  EXPECT_EQ(lines, 72u);
  EXPECT_NE(r.out.find("c70_hs4_u2.5_f20 concentration=0.7 hs=4 speed=2.5 floe_size=20 "
                       "floe_thickness=1.0 field_size=600"),
            std::string::npos)
      << r.out;
  // Every case's overrides are valid for the scenario (first and last in the factorial order).
  for (const char* sets :
       {" --set blocks.ice.field.generate.concentration=0.3 --set environment.waves.hs=2"
        " --set blocks.ship.speed_control.speed=1.0 --set blocks.ship.velocity[0]=1.0"
        " --set blocks.gear.winch.speed=1.0",
        " --set blocks.ice.field.generate.floe_size=20 --set blocks.ice.field.generate.thickness=1"
        " --set blocks.ice.field.generate.width=600 --set blocks.ice.field.generate.length=600"
        " --set 'blocks.ice.field.generate.offset=[40, -320]'"}) {
    const auto c = run_icesim("check " + example("crab_pot_retrieval.yaml") + sets, dir);
    EXPECT_EQ(c.status, 0) << c.err;
  }
  std::filesystem::remove_all(dir);
}

// The step-halving ensemble (tools/bench_step_halving.sh): 2 steps x 6 realisations, and the
// overrides of its cases are valid for the scenario.
TEST(CrabPotScenario, StepHalvingSweepListsTwoStepsOverSixRealisations) {
  const auto dir = scratch_dir("crab-step-halving");
  const auto r = run_icesim("sweep " + example("crab_pot_step_halving.yaml") + " --list", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  std::size_t lines = 0;
  for (char c : r.out) lines += c == '\n';
  EXPECT_EQ(lines, 12u);
  EXPECT_NE(r.out.find("dt5ms_r6 step=0.005 realisation=6"), std::string::npos) << r.out;
  const auto c = run_icesim("check " + example("crab_pot_retrieval.yaml") +
                                " --set simulation.integrator.step=0.005 --set simulation.seed=6"
                                " --set environment.waves.seed=6",
                            dir);
  EXPECT_EQ(c.status, 0) << c.err;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace icesim
