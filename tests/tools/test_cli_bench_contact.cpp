// `icesim bench contact`: its output lines, the untimed settling steps, the note on a pack that
// is still settling while timed, bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "tests/tools/cli_harness.hpp"

namespace icesim {
namespace {

const std::string kTenths =
    "contacts per floe-step in the first and last tenth of the timed steps: ";

// The contacts per floe-step over the first and last tenth of the timed steps.
std::pair<double, double> tenths(const std::string& out) {
  const auto p = out.find(kTenths);
  if (p == std::string::npos) return {std::nan(""), std::nan("")};
  const auto comma = out.find(", ", p + kTenths.size());
  if (comma == std::string::npos) return {std::nan(""), std::nan("")};
  return {std::stod(out.substr(p + kTenths.size())), std::stod(out.substr(comma + 2))};
}

// Straight from the compaction (no settling) a small pack first pushes its millimetre overlaps
// apart and then closes again under the confinement: its contacts per floe-step change by far
// more than 5 % while timed, and the report says so. Settled for 3000 steps (measured: 2.14 and
// 2.15 contacts per floe-step over the next 500), it says nothing.
TEST(CliBenchContact, ReportsTheSettlingAndAPackStillSettling) {
  const auto dir = testing::scratch_dir("bench-contact");
  const std::string base = "bench contact --floes 60 --concentration 0.7";
  const testing::CliResult young = testing::run_icesim(base + " --steps 100 --settle 0", dir);
  ASSERT_EQ(young.status, 0) << young.err;
  EXPECT_GT(testing::number_after(young.out, "floe-steps/s: "), 0.0) << young.out;
  EXPECT_NE(young.out.find("(after 0 untimed)"), std::string::npos) << young.out;
  const auto [first, last] = tenths(young.out);
  EXPECT_GT(std::abs(last - first), 0.05 * std::max(first, last)) << young.out;
  EXPECT_NE(young.out.find("note: the pack was still settling"), std::string::npos) << young.out;

  const testing::CliResult settled = testing::run_icesim(base + " --steps 500 --settle 3000", dir);
  ASSERT_EQ(settled.status, 0) << settled.err;
  EXPECT_NE(settled.out.find("(after 3000 untimed)"), std::string::npos) << settled.out;
  const auto [a, b] = tenths(settled.out);
  EXPECT_NEAR(a, b, 0.05 * std::max(a, b)) << settled.out;
  EXPECT_GT(a, 1.5) << settled.out;  // a pack: every floe touches its neighbours
  EXPECT_EQ(settled.out.find("note: the pack was still settling"), std::string::npos)
      << settled.out;
}

TEST(CliBenchContact, BadSettleExitsTwoNamingTheOption) {
  const auto dir = testing::scratch_dir("bench-contact-bad");
  for (const std::string bad : {"-1", "ten", "2.5", "1e30"}) {
    const testing::CliResult b = testing::run_icesim(
        "bench contact --floes 20 --concentration 0.7 --steps 5 --settle " + bad, dir);
    EXPECT_EQ(b.status, 2) << bad;
    EXPECT_NE(b.err.find("--settle"), std::string::npos) << b.err;
    EXPECT_TRUE(b.out.empty()) << b.out;
  }
}

}  // namespace
}  // namespace icesim
