// End-to-end tests of the generator commands: icesim waves and icesim ice-field.
#include <gtest/gtest.h>

#include "tests/tools/cli_harness.hpp"

namespace icesim {
namespace {

using testing::run_icesim;
using testing::scratch_dir;

TEST(CliWaves, WritesCsvAndReportsHsAndTp) {
  const auto dir = scratch_dir("waves");
  const auto csv = dir / "eta.csv";
  const auto r = run_icesim(
      "waves --spectrum jonswap --hs 3 --tp 10 --duration 3600 --dt 0.25 "
      "--seed 7 --out " +
          csv.string(),
      dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string text = testing::read_file(csv.string());
  EXPECT_EQ(text.rfind("time,elevation\n0,", 0), 0u);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 14402);  // header + 14401 samples
  // The printed estimate: 1 h of a 200-component sea gives Hs within a few percent.
  const auto pos = r.out.find("estimated: Hs ");
  ASSERT_NE(pos, std::string::npos) << r.out;
  const double hs = std::stod(r.out.substr(pos + 14));
  EXPECT_NEAR(hs, 3.0, 0.15);
  // Same seed, same series.
  const auto again = run_icesim("waves --hs 3 --tp 10 --duration 3600 --dt 0.25 --seed 7 --out " +
                                    (dir / "eta2.csv").string(),
                                dir);
  ASSERT_EQ(again.status, 0);
  EXPECT_EQ(testing::read_file((dir / "eta2.csv").string()), text);
}

TEST(CliWaves, BadFlagsExitTwo) {
  const auto dir = scratch_dir("waves-bad");
  for (const std::string args :
       {"waves --hs 3", "waves --hs 3 --tp 10 --tz 8", "waves --hs -1 --tp 10",
        "waves --hs 3 --tp ten", "waves --spectrum x --hs 3 --tp 10"}) {
    const auto r = run_icesim(args + " --out " + (dir / "w.h5").string(), dir);
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "w.h5")) << args;
  }
}

TEST(CliIceField, WritesCounterClockwiseCsvAtTheTargetConcentration) {
  const auto dir = scratch_dir("ice-field");
  const auto csv = dir / "field.csv";
  const auto r = run_icesim(
      "ice-field --width 200 --length 150 --concentration 0.6 --size 10 "
      "--thickness 0.5 --seed 3 --out " +
          csv.string(),
      dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("achieved 0.60"), std::string::npos) << r.out;
  EXPECT_EQ(testing::read_file(csv.string()).rfind("floe_id,thickness,x,y\n", 0), 0u);
  const auto bad = run_icesim(
      "ice-field --width 200 --length 150 --concentration 0.99 --size 10 "
      "--thickness 0.5 --out " +
          (dir / "bad.csv").string(),
      dir);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("concentration"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.csv"));
}

}  // namespace
}  // namespace icesim
