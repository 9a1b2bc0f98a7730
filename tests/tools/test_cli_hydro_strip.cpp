// icesim hydro strip: in process (command_hydro_strip) and end to end (skipped until the lead
// registers the subcommand in tools/cli.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/triangle_mesh.hpp"
#include "hydro/hydro_database_h5.hpp"
#include "hydro/wamit_reader.hpp"
#include "tests/tools/cli_harness.hpp"
#include "tools/cli.hpp"
#include "tools/command_hydro_strip.hpp"

namespace icesim {
namespace {

using testing::run_icesim;
using testing::scratch_dir;

const std::string kCrab = std::string(ICESIM_SOURCE_DIR) + "/scenarios/vessels/crab_vessel/";

TEST(CliHydroStrip, InProcessWritesDatabaseWamitAndMesh) {
  const auto dir = scratch_dir("hydro-strip");
  const std::string out = (dir / "db.h5").string(), root = (dir / "crab").string(),
                    mesh = (dir / "hull.stl").string();
  ::testing::internal::CaptureStdout();
  const int status = tools::command_hydro_strip(
      {"--sections", kCrab + "sections.yaml", "--condition", kCrab + "condition.yaml",
       "--frequencies", "0.4:1.6:4", "--headings", "180,90,152", "--wamit", root, "--mesh", mesh,
       "--out", out});
  const std::string printed = ::testing::internal::GetCapturedStdout();
  ASSERT_EQ(status, 0);
  EXPECT_NE(printed.find("displacement 1700."), std::string::npos) << printed;
  EXPECT_NE(printed.find("headings: 90 152 180 deg"), std::string::npos) << printed;

  const hydro::HydroDatabase db = hydro::read_hydro_database_h5(out);
  ASSERT_EQ(db.num_frequencies(), 4u);
  EXPECT_DOUBLE_EQ(db.omega_rad_s[1], 0.8);
  ASSERT_EQ(db.num_headings(), 3u);
  EXPECT_NEAR(db.heading_rad[1], 152.0 * std::numbers::pi / 180.0, 1e-12);
  // The WAMIT files carry the same data (17 significant digits: a round trip to round-off; the
  // periods 2 pi / w are what limits it, hence 1e-12 rather than exact).
  hydro::WamitOptions wo;
  wo.rho_kg_m3 = db.rho_kg_m3;
  wo.g_m_s2 = db.g_m_s2;
  const hydro::HydroDatabase w = hydro::read_wamit(hydro::WamitFiles::from_root(root, true), wo);
  ASSERT_EQ(w.num_frequencies(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(w.omega_rad_s[k], db.omega_rad_s[k], 1e-12);
    EXPECT_NEAR(w.added_mass[k](2, 2), db.added_mass[k](2, 2), 1e-10 * db.added_mass[k](2, 2));
    EXPECT_NEAR(w.radiation_damping[k](4, 4), db.radiation_damping[k](4, 4),
                1e-10 * db.radiation_damping[k](4, 4));
    EXPECT_NEAR(std::abs(w.excitation_at(2, k, 2) - db.excitation_at(2, k, 2)), 0.0,
                1e-10 * std::abs(db.excitation_at(2, k, 2)));
  }
  EXPECT_NEAR(w.hydrostatic_stiffness(2, 2), db.hydrostatic_stiffness(2, 2),
              1e-10 * db.hydrostatic_stiffness(2, 2));
  // The mesh is closed, its origin on the waterline at the reference point: the volume below
  // z = 0 is the displaced volume (0.5 %: ruled mesh against trapezoidal sections, as in
  // tests/hydro/test_crab_vessel.cpp).
  const core::TriangleMesh m = core::read_mesh(mesh);
  EXPECT_TRUE(m.is_closed());
  const auto pos = printed.find("volume below the waterline ");
  ASSERT_NE(pos, std::string::npos) << printed;
  EXPECT_NEAR(std::stod(printed.substr(pos + 27)) / (1.7e6 / 1025.0), 1.0, 0.005);
}

TEST(CliHydroStrip, InProcessBadFlagsAndFilesThrowAndWriteNothing) {
  const auto dir = scratch_dir("hydro-strip-bad");
  const std::string out = (dir / "db.h5").string();
  const std::vector<std::string> base = {
      "--sections", kCrab + "sections.yaml", "--condition", kCrab + "condition.yaml", "--out", out};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = base;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  const std::vector<std::vector<std::string>> usage = {
      with({"--frequencies", "1.0:0.5:5"}),
      with({"--frequencies", "0.5:1.0"}),
      with({"--frequencies", "0.5:1.0:2.5"}),
      with({"--headings", "180,x"}),
      with({"--headings", "180,180"}),
      with({"--headings", "400"}),
      with({"--speed", "-1"}),
      with({"--mesh", (dir / "hull.ply").string()}),
      with({"--panels", "2"}),
      with({"--bogus", "1"}),
      {"--sections", kCrab + "sections.yaml", "--out", out}};
  for (const auto& args : usage) {
    EXPECT_THROW(tools::command_hydro_strip(args), tools::UsageError) << args[args.size() - 1];
  }
  const std::vector<std::vector<std::string>> input = {
      {"--sections", (dir / "missing.yaml").string(), "--condition", kCrab + "condition.yaml",
       "--out", out},
      {"--sections", kCrab + "sections.yaml", "--condition", kCrab + "sections.yaml", "--out",
       out}};  // a body plan is not a loading condition: unknown key 'stations'
  for (const auto& args : input)
    EXPECT_THROW(tools::command_hydro_strip(args), core::InputError) << args[1] << " " << args[3];
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliHydroStrip, EndToEnd) {
  const auto dir = scratch_dir("hydro-strip-e2e");
  const auto probe = run_icesim("hydro strip", dir);
  if (probe.err.find("unknown") != std::string::npos &&
      probe.err.find("--sections") == std::string::npos)
    GTEST_SKIP() << "the icesim binary does not know 'hydro strip' yet: " << probe.err;
  EXPECT_EQ(probe.status, 2) << probe.err;  // no flags: a usage error
  const std::string out = (dir / "db.h5").string();
  const auto r =
      run_icesim("hydro strip --sections " + kCrab + "sections.yaml --condition " + kCrab +
                     "condition.yaml --frequencies 0.5:1.5:3 --headings 180 " + "--out " + out,
                 dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("wrote " + out), std::string::npos) << r.out;
  EXPECT_EQ(hydro::read_hydro_database_h5(out).num_frequencies(), 3u);
  const auto bad =
      run_icesim("hydro strip --sections " + kCrab + "sections.yaml --condition " + kCrab +
                     "condition.yaml --headings north --out " + (dir / "bad.h5").string(),
                 dir);
  EXPECT_EQ(bad.status, 2) << bad.err;
  EXPECT_NE(bad.err.find("--headings"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.h5"));
}

}  // namespace
}  // namespace icesim
