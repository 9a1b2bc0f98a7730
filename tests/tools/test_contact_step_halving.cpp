// Halving the contact step changes the significant force of a reference case by less than 5 %
// (issue 8). The reference is deterministic: the crab vessel's hull pushed at 1.5 m/s into a
// 30 % field of 10 m floes in calm water (scenarios/examples/hull_through_ice.yaml with heun, the
// crab scenario's integrator) for its first 13.5 s, the eight impacts before floe-floe collisions
// make the field chaotic. Past that, runs at different steps follow different trajectories and
// only ensembles compare (tools/bench_step_halving.sh, docs/crab_pot.md); up to it, every impact
// converges with the step. Measured: 298 354 N at 10 ms, 298 430 N at 5 ms (0.03 %).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "tests/tools/cli_harness.hpp"

namespace icesim {
namespace {

using testing::example;
using testing::run_icesim;
using testing::scratch_dir;

double json_number(const std::string& json, const std::string& key) {
  const auto p = json.find("\"" + key + "\":");
  if (p == std::string::npos) {
    ADD_FAILURE() << "no " << key << " in " << json;
    return NAN;
  }
  return std::strtod(json.c_str() + p + key.size() + 3, nullptr);
}

struct Stats {
  double significant = NAN, max = NAN, peaks = NAN;
};

Stats run_at(const std::filesystem::path& dir, const std::string& step) {
  const std::string out = (dir / ("dt" + step)).string();
  const auto r = run_icesim(
      "run " + example("examples/hull_through_ice.yaml") + " --out " + out +
          " --quiet --set simulation.integrator.method=heun --set simulation.integrator.step=" +
          step +
          " --set simulation.output_interval=0.02 --set simulation.duration=13.5"
          " --set blocks.ice.field.generate.concentration=0.3"
          " --set blocks.ice.field.generate.width=90",
      dir);
  EXPECT_EQ(r.status, 0) << r.err;
  const auto s = run_icesim("stats " + out + "/results.h5 --cut-region none --json", dir);
  EXPECT_EQ(s.status, 0) << s.err;
  return {json_number(s.out, "significant_force_n"), json_number(s.out, "max_force_n"),
          json_number(s.out, "peak_count")};
}

TEST(ContactStepHalving, SignificantForceOfTheHullReferenceChangesByLessThanFivePercent) {
  const auto dir = scratch_dir("step-halving");
  const Stats coarse = run_at(dir, "0.01");
  const Stats fine = run_at(dir, "0.005");
  ASSERT_GT(coarse.significant, 1e5);  // the impacts happened (about 0.3 MN)
  EXPECT_EQ(coarse.peaks, fine.peaks);
  EXPECT_LT(std::abs(fine.significant / coarse.significant - 1.0), 0.05);
  EXPECT_LT(std::abs(fine.max / coarse.max - 1.0), 0.05);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace icesim
