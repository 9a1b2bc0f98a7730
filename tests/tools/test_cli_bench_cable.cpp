// `icesim bench cable`: its output lines, the options of the IMEX Newton iteration, bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/tools/cli_harness.hpp"

namespace icesim {
namespace {

TEST(CliBenchCable, DeducedStageDerivativesSaveThreeEvaluationsPerStep) {
  const auto dir = testing::scratch_dir("bench-cable");
  const std::string base = "bench cable --nodes 10 --seconds 2 --no-reference";
  const testing::CliResult evaluated =
      testing::run_icesim(base + " --evaluate-stage-rhs --jacobian-refresh 0", dir);
  ASSERT_EQ(evaluated.status, 0) << evaluated.err;
  const testing::CliResult deduced = testing::run_icesim(base + " --jacobian-refresh 0", dir);
  ASSERT_EQ(deduced.status, 0) << deduced.err;
  for (const auto* r : {&evaluated, &deduced}) {
    EXPECT_GT(testing::number_after(r->out, "node-steps/s: "), 0.0) << r->out;
    EXPECT_GT(testing::number_after(r->out, "real-time factor: "), 0.0) << r->out;
    EXPECT_GT(testing::number_after(r->out, "newton iterations per step: "), 0.0) << r->out;
  }
  const std::string key = "right-hand-side evaluations per step (explicit + implicit): ";
  const double e = testing::number_after(evaluated.out, key),
               d = testing::number_after(deduced.out, key);
  // imex_ark324 has 3 implicit stages: one evaluation fewer each (measured 14.125 and 11.125
  // after the default 10 s of settling, 15.596 and 12.596 from the release:
  // the Newton counts agree here; bound 0.1 should a halving move between the runs).
  EXPECT_NEAR(e - d, 3.0, 0.1) << evaluated.out << deduced.out;
  // The refresh (default: before a stage's 5th solve) adds Jacobian setups, never evaluations.
  const testing::CliResult refreshed = testing::run_icesim(base, dir);
  ASSERT_EQ(refreshed.status, 0) << refreshed.err;
  EXPECT_GT(testing::number_after(refreshed.out, key), 0.0) << refreshed.out;
}

TEST(CliBenchCable, DefaultIsAdaptiveBdfAndStepSelectsTheFixedImexMethod) {
  const auto dir = testing::scratch_dir("bench-cable-adaptive");
  const testing::CliResult bdf = testing::run_icesim("bench cable --nodes 10 --seconds 2", dir);
  ASSERT_EQ(bdf.status, 0) << bdf.err;
  EXPECT_NE(bdf.out.find("cvode_bdf (max order 2)"), std::string::npos) << bdf.out;
  EXPECT_GT(testing::number_after(bdf.out, "error test failures: "), -1.0) << bdf.out;
  // CVODE: about one Newton iteration (one full evaluation) per step (measured 1.31 here, 1.4
  // at N = 100), against ~6-7 for the fixed-step IMEX method.
  EXPECT_LT(testing::number_after(bdf.out, "newton iterations per step: "), 3.0) << bdf.out;
  // Against the fixed-step reference (N = 10, 2 s after the default 10 s of settling: measured
  // RMS error 4.4e-4, largest deviation 0.74 % of the RMS; from the release, --settle 0: 4.6e-3,
  // 2.6 %); a broken dense output or misplaced samples give tens of percent.
  EXPECT_LT(testing::number_after(bdf.out, "rms error "), 2e-2) << bdf.out;
  EXPECT_LT(testing::number_after(bdf.out, "max error "), 0.1) << bdf.out;
  const testing::CliResult fixed =
      testing::run_icesim("bench cable --nodes 10 --seconds 2 --step 0.05 --no-reference", dir);
  ASSERT_EQ(fixed.status, 0) << fixed.err;
  EXPECT_NE(fixed.out.find("imex_ark324 step 0.05 s"), std::string::npos) << fixed.out;
  const testing::CliResult ark = testing::run_icesim(
      "bench cable --nodes 10 --seconds 2 --method imex_ark324_adaptive --no-reference", dir);
  ASSERT_EQ(ark.status, 0) << ark.err;
  EXPECT_NE(ark.out.find("imex_ark324_adaptive rtol"), std::string::npos) << ark.out;
  EXPECT_GT(testing::number_after(ark.out, "real-time factor: "), 0.0) << ark.out;
}

TEST(CliBenchCable, SettlesUntimedThenTimesAndComparesFromTheSettledState) {
  const auto dir = testing::scratch_dir("bench-cable-settle");
  const testing::CliResult r =
      testing::run_icesim("bench cable --nodes 10 --settle 0.5 --seconds 0.5", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("timed from t = 0.5 s: settled 0.5 s untimed (imex_ark324 step 0.00625 s"),
            std::string::npos)
      << r.out;
  // The timed method against the reference over (0.5, 1] s (measured: RMS error 3.2e-3, largest
  // deviation 0.56 % of the RMS). The exact handover of the settled state and time is tested in
  // tests/gear/test_cable_benchmark_settle.cpp.
  EXPECT_LT(testing::number_after(r.out, "rms error "), 2e-2) << r.out;
  EXPECT_LT(testing::number_after(r.out, "max error "), 0.05) << r.out;
  // Sample times run from the settled start: the largest deviation lies in (0.5, 1] s.
  const double t = testing::number_after(r.out, "of the rms (at t = ");
  EXPECT_GT(t, 0.55) << r.out;
  EXPECT_LE(t, 1.0 + 1e-9) << r.out;
  const testing::CliResult none =
      testing::run_icesim("bench cable --nodes 10 --settle 0 --seconds 0.5 --no-reference", dir);
  ASSERT_EQ(none.status, 0) << none.err;
  EXPECT_NE(none.out.find("not settled"), std::string::npos) << none.out;
  EXPECT_EQ(none.out.find("settled 0"), std::string::npos) << none.out;
  for (const std::string bad : {"-1", "ten", "nan"}) {
    const testing::CliResult b =
        testing::run_icesim("bench cable --nodes 10 --seconds 0.5 --settle " + bad, dir);
    EXPECT_EQ(b.status, 2) << bad;
    EXPECT_NE(b.err.find("--settle"), std::string::npos) << b.err;
    EXPECT_TRUE(b.out.empty()) << b.out;
  }
}

TEST(CliBenchCable, BadMaxOrderExitsTwo) {
  const auto dir = testing::scratch_dir("bench-cable-bad-order");
  const testing::CliResult r =
      testing::run_icesim("bench cable --nodes 10 --seconds 1 --max-order 6", dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--max-order"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(CliBenchCable, BadJacobianRefreshExitsTwo) {
  const auto dir = testing::scratch_dir("bench-cable-bad");
  const testing::CliResult r =
      testing::run_icesim("bench cable --nodes 10 --seconds 1 --jacobian-refresh 1", dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--jacobian-refresh"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

}  // namespace
}  // namespace icesim
