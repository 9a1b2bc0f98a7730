// End-to-end tests of icesim run / check: results layout, exit codes, messages, no partial files.
#include <gtest/gtest.h>
#include <hdf5.h>

#include "tests/tools/cli_harness.hpp"

namespace icesim {
namespace {

using testing::example;
using testing::run_icesim;
using testing::scratch_dir;

bool has_dataset(hid_t f, const char* path) { return H5Lexists(f, path, H5P_DEFAULT) > 0; }

std::string read_string(hid_t f, const char* path) {
  const hid_t ds = H5Dopen2(f, path, H5P_DEFAULT);
  const hid_t type = H5Dget_type(ds);
  char* p = nullptr;
  H5Dread(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &p);
  std::string s = p ? p : "";
  const hid_t space = H5Dget_space(ds);
  H5Dvlen_reclaim(type, space, H5P_DEFAULT, &p);
  H5Sclose(space);
  H5Tclose(type);
  H5Dclose(ds);
  return s;
}

std::string units_of(hid_t f, const char* path) {
  const hid_t ds = H5Dopen2(f, path, H5P_DEFAULT);
  const hid_t attr = H5Aopen(ds, "units", H5P_DEFAULT);
  const hid_t type = H5Aget_type(attr);
  std::string s(H5Tget_size(type), '\0');
  H5Aread(attr, type, s.data());
  H5Tclose(type);
  H5Aclose(attr);
  H5Dclose(ds);
  return s.c_str();
}

TEST(CliRun, GoodScenarioWritesTheDocumentedResults) {
  const auto dir = scratch_dir("run-good");
  const auto r =
      run_icesim("run " + example("examples/tumbling_body.yaml") + " --quiet --out " +
                     dir.string() + " --set simulation.duration=5 --set blocks[0].mass=2",
                 dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("results: " + (dir / "results.h5").string()), std::string::npos);
  EXPECT_TRUE(r.err.empty()) << r.err;  // --quiet and not a terminal: nothing on stderr
  const hid_t f = H5Fopen((dir / "results.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  for (const char* p :
       {"/time", "/body/pose_position", "/body/pose_orientation", "/body/twist_linear",
        "/body/twist_angular", "/body/kinetic_energy", "/body/angular_momentum",
        "/body/state/orientation", "/meta/icesim_version", "/meta/git_hash", "/meta/scenario",
        "/meta/seed", "/meta/wall_time", "/meta/overrides"})
    EXPECT_TRUE(has_dataset(f, p)) << p;
  EXPECT_EQ(units_of(f, "/time"), "s");
  EXPECT_EQ(units_of(f, "/body/pose_position"), "m");
  EXPECT_EQ(units_of(f, "/body/kinetic_energy"), "J");
  // 5 s at 0.01 s intervals: 501 rows.
  const hid_t ds = H5Dopen2(f, "/time", H5P_DEFAULT);
  const hid_t space = H5Dget_space(ds);
  hsize_t n = 0;
  H5Sget_simple_extent_dims(space, &n, nullptr);
  EXPECT_EQ(n, 501u);
  H5Sclose(space);
  H5Dclose(ds);
  // Overrides are applied and recorded.
  EXPECT_EQ(read_string(f, "/meta/overrides"), "simulation.duration=5\nblocks[0].mass=2\n");
  EXPECT_NE(read_string(f, "/meta/scenario").find("mass: 2"), std::string::npos);
  EXPECT_NE(read_string(f, "/meta/scenario").find("duration: 5"), std::string::npos);
  H5Fclose(f);
  // Nothing but the final file is left behind.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    files += e.path().filename().string().find("results.h5") == 0;
  EXPECT_EQ(files, 1);
}

struct BadCase {
  const char* name;
  std::string args;
  std::string message;
};

TEST(CliRun, EachKindOfBadInputExitsTwoWithAMessageAndWritesNothing) {
  const auto dir = scratch_dir("run-bad");
  const std::string good = example("examples/tumbling_body.yaml");
  std::ofstream(dir / "bad_value.yaml") << testing::read_file(good).replace(
      testing::read_file(good).find("mass: 1.0"), 9, "mass: -3.");
  std::ofstream(dir / "syntax.yaml") << "simulation: {duration: 1\n";
  const std::vector<BadCase> cases = {
      {"missing file", "run " + (dir / "none.yaml").string(), "cannot open the scenario file"},
      {"bad value", "run " + (dir / "bad_value.yaml").string(),
       "bad_value.yaml:15:11: blocks[0].mass: expected a positive number, got -3."},
      {"bad syntax", "run " + (dir / "syntax.yaml").string(), "not valid YAML"},
      {"bad key", "run " + good + " --set blocks[0].massive=2", "blocks[0].massive: unknown key"},
      {"bad override", "run " + good + " --set simulation.duration=-1",
       "--set simulation.duration=-1: simulation.duration: expected a positive number, got -1"},
      {"bad flag", "run " + good + " --fast", "unknown option '--fast'"},
      {"no file", "run", "expected one scenario FILE"},
      {"bad command", "fly", "unknown command 'fly'"},
  };
  for (const auto& c : cases) {
    const auto out = dir / "out";
    std::filesystem::remove_all(out);
    const auto r = run_icesim(c.args + " --out " + out.string(), dir);
    EXPECT_EQ(r.status, 2) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.name << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.name << ": one line: " << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.name << ": wrote output";
  }
}

TEST(CliRun, DivergingRunExitsOneWithoutAResultsFile) {
  const auto dir = scratch_dir("run-diverge");
  // A body spun at 1e150 deg/s about an unstable axis overflows within a few steps.
  std::ofstream(dir / "diverge.yaml") << R"(simulation:
  duration: 10
  output_interval: 0.1
  integrator: {method: rk4, step: 0.1}
blocks:
  - type: rigid_body
    mass: 1
    inertia: [1, 2, 3]
    angular_velocity: [1.0e150, 1.0e150, 1.0e150]
)";
  const auto r = run_icesim(
      "run " + (dir / "diverge.yaml").string() + " --out " + (dir / "out").string() + " --quiet",
      dir);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("diverged"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "results.h5"));
  for (const auto& e : std::filesystem::directory_iterator(dir / "out"))
    ADD_FAILURE() << "left behind: " << e.path();
}

TEST(CliCheck, PrintsTheResolvedScenarioAndRunsNothing) {
  const auto dir = scratch_dir("check");
  const auto r = run_icesim("check " + example("examples/tumbling_body.yaml"), dir);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("valid (1 blocks, 13 states)"), std::string::npos);
  EXPECT_NE(r.out.find("gravity: false"), std::string::npos);
}

TEST(Cli, HelpAndVersion) {
  const auto dir = scratch_dir("help");
  auto r = run_icesim("--help", dir);
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("icesim run FILE"), std::string::npos);
  r = run_icesim("--version", dir);
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out.rfind("icesim ", 0), 0u);
}

}  // namespace
}  // namespace icesim
