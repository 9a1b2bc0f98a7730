// icesim hydro fit: in process (command_hydro_fit) and end to end (the icesim binary, once the
// lead registers the subcommand). The input is a heave-only database whose damping has the
// closed-form kernel of tests/hydro/synthetic_radiation.hpp, written as WAMIT files and as HDF5.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/errors.hpp"
#include "hydro/hydro_database_h5.hpp"
#include "hydro/wamit_reader.hpp"
#include "tests/hydro/synthetic_radiation.hpp"
#include "tests/tools/cli_harness.hpp"
#include "tools/cli.hpp"
#include "tools/command_hydro_fit.hpp"

namespace icesim {
namespace {

hydro::HydroDatabase heave_database() {
  const hydro::testing::SyntheticKernel k = hydro::testing::heave_kernel();
  hydro::HydroDatabase db;
  db.omega_rad_s = hydro::testing::frequency_grid(0.05, 6.0, 120);
  db.has_added_mass_inf = true;
  db.added_mass_inf(2, 2) = 6.0e5;
  for (double w : db.omega_rad_s) {
    core::Mat6 a = core::Mat6::Zero(), b = core::Mat6::Zero();
    a(2, 2) = 6.0e5 + k.added_mass_minus_inf(w);
    b(2, 2) = k.damping(w);
    db.added_mass.push_back(a);
    db.radiation_damping.push_back(b);
  }
  return db;
}

TEST(HydroFitCommand, InProcessFitsHeaveAndWritesTheModels) {
  const auto dir = testing::scratch_dir("hydro-fit");
  const auto in = dir / "heave.h5";
  hydro::write_hydro_database_h5(heave_database(), in);
  const auto out = dir / "fitted.h5";
  const int rc = tools::command_hydro_fit(
      {"--database", in.string(), "--out", out.string(), "--max-order", "10"});
  ASSERT_EQ(rc, 0);
  const hydro::HydroDatabase fitted = hydro::read_hydro_database_h5(out);
  ASSERT_EQ(fitted.radiation_models.size(), 1u);
  const auto& m = fitted.radiation_models[0];
  EXPECT_EQ(m.force_dof, 2);
  EXPECT_EQ(m.velocity_dof, 2);
  EXPECT_LE(m.order(), 10);
  EXPECT_LT(m.fit_error, 0.02);  // the default tolerance
  // The kernel is an exact order-4 system: the fit needs no more than a few states.
  EXPECT_LE(m.order(), 6);
}

TEST(HydroFitCommand, InProcessReadsWamitAndRejectsBadFlags) {
  const auto dir = testing::scratch_dir("hydro-fit-wamit");
  hydro::write_wamit(heave_database(), hydro::WamitFiles::from_root(dir / "heave", false));
  const auto out = dir / "w.h5";
  ASSERT_EQ(tools::command_hydro_fit({"--wamit", (dir / "heave").string(), "--out", out.string()}),
            0);
  EXPECT_EQ(hydro::read_hydro_database_h5(out).radiation_models.size(), 1u);
  EXPECT_THROW(tools::command_hydro_fit({}), tools::UsageError);
  EXPECT_THROW(tools::command_hydro_fit({"--wamit", "a", "--database", "b"}), tools::UsageError);
  EXPECT_THROW(tools::command_hydro_fit({"--database", "x.h5", "--max-order", "1"}),
               tools::UsageError);
  EXPECT_THROW(tools::command_hydro_fit({"--database", "x.h5", "--bogus", "1"}), tools::UsageError);
  EXPECT_THROW(tools::command_hydro_fit({"--database", (dir / "missing.h5").string()}),
               core::InputError);
}

TEST(HydroFitCommand, EndToEndPrintsOrderAndError) {
  const auto dir = testing::scratch_dir("hydro-fit-e2e");
  const auto in = dir / "heave.h5";
  hydro::write_hydro_database_h5(heave_database(), in);
  const auto help = testing::run_icesim("hydro fit --database " + in.string(), dir);
  if (help.err.find("unknown") != std::string::npos || help.status == 2) {
    // Until the lead registers `hydro fit` in tools/cli.cpp the binary does not know it.
    if (help.out.find("3,3") == std::string::npos)
      GTEST_SKIP() << "icesim does not know `hydro fit` yet: " << help.err;
  }
  ASSERT_EQ(help.status, 0) << help.err;
  EXPECT_NE(help.out.find("3,3"), std::string::npos) << help.out;
  EXPECT_TRUE(std::filesystem::exists(dir / "heave_fitted.h5"));
  const auto bad = testing::run_icesim("hydro fit --max-order 3", dir);
  EXPECT_EQ(bad.status, 2);
}

}  // namespace
}  // namespace icesim
