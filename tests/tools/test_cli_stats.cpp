// icesim stats end to end: synthetic results files with known peaks, JSON parsed back, errors.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>

#include "tests/tools/cli_harness.hpp"
#include "tools/json_value.hpp"

namespace icesim {
namespace {

using testing::run_icesim;
using testing::scratch_dir;

void write(hid_t file, const std::string& path, const std::vector<double>& v, hsize_t width) {
  const hsize_t dims[2] = {v.size() / width, width};
  const hid_t space = H5Screate_simple(width == 1 ? 1 : 2, dims, nullptr);
  const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  const hid_t ds =
      H5Dcreate2(file, path.c_str(), H5T_NATIVE_DOUBLE, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Dclose(ds);
  H5Pclose(lcpl);
  H5Sclose(space);
}

// The series of test_ice_load_statistics.cpp as a results file: |F| = 0 5 7 0 0 3 0 10 12 8 0 2 0
// spread over x and y as a 3-4-5 triangle (|(3a, 4a, 0)| = 5a), floes in starboard at samples 2..6.
std::string make_results(const std::filesystem::path& dir, bool second_force = false,
                         bool floes = true) {
  const std::vector<double> mag = {0, 5, 7, 0, 0, 3, 0, 10, 12, 8, 0, 2, 0};
  std::vector<double> t, f;
  for (std::size_t i = 0; i < mag.size(); ++i) {
    t.push_back(0.5 * static_cast<double>(i));
    f.insert(f.end(), {0.6 * mag[i], -0.8 * mag[i], 0.0});
  }
  const std::string path = (dir / "results.h5").string();
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  write(file, "/time", t, 1);
  write(file, "/ice/hull_wrench_force", f, 3);
  if (second_force) write(file, "/ice2/hull_wrench_force", f, 3);
  if (floes) {
    write(file, "/ice/floes_in_starboard", {0, 0, 1, 2, 2, 0, 1, 0, 0, 0, 0, 0, 0}, 1);
    write(file, "/ice/floes_in_critical", {0, 0, 0, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0}, 1);
  }
  write(file, "/ice/contact_count", mag, 1);
  H5Fclose(file);
  return path;
}

TEST(CliStats, PrintsTheStatisticsOfTheCutWindow) {
  const auto dir = scratch_dir("stats-text");
  const auto r = run_icesim("stats " + make_results(dir), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  // Window samples 2..6 (t = 1 .. 3 s): events 7 and 3 N, ceil(0.3 * 2) = 1 peak averaged.
  EXPECT_NE(r.out.find("cut window:        [1, 3] s (5 samples, region 'starboard')"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("significant force: 7 N (mean of the largest 1 of 2 peaks"),
            std::string::npos);
  EXPECT_NE(r.out.find("median floes in starboard: 1"), std::string::npos);
  EXPECT_NE(r.out.find("median floes in critical: 0"), std::string::npos);
}

TEST(CliStats, JsonParsesBackWithTheHandComputedValues) {
  const auto dir = scratch_dir("stats-json");
  const std::string file = make_results(dir);
  auto r = run_icesim("stats " + file + " --json --top-fraction 1", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const tools::JsonValue j = tools::parse_json(r.out);
  // Float tolerances: |F| is recomputed from (0.6 a, -0.8 a, 0), exact to a few ulps.
  EXPECT_NEAR(j.find("significant_force_n")->number, 5.0, 1e-12);  // (7 + 3) / 2
  EXPECT_EQ(j.find("peak_count")->number, 2.0);
  EXPECT_NEAR(j.find("max_force_n")->number, 7.0, 1e-12);
  EXPECT_NEAR(j.find("mean_force_n")->number, 2.0, 1e-12);
  EXPECT_EQ(j.find("cut_t0_s")->number, 1.0);
  EXPECT_EQ(j.find("cut_t1_s")->number, 3.0);
  EXPECT_EQ(j.find("force_dataset")->text, "/ice/hull_wrench_force");
  EXPECT_EQ(j.find("median_floes")->find("starboard")->number, 1.0);
  // Cut on the critical region (samples 3..4, |F| = 0 0): no peaks.
  r = run_icesim("stats " + file + " --json --cut-region critical", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(tools::parse_json(r.out).find("peak_count")->number, 0.0);
  // Up-crossings of 4 N over the window: one interval, peak 7.
  r = run_icesim("stats " + file + " --json --peak-method upcrossing --threshold 4", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(tools::parse_json(r.out).find("peak_count")->number, 1.0);
}

TEST(CliStats, WithoutFloeCountsTheWholeSeriesIsUsed) {
  const auto dir = scratch_dir("stats-whole");
  const auto r = run_icesim("stats " + make_results(dir, false, false) + " --json", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const tools::JsonValue j = tools::parse_json(r.out);
  EXPECT_FALSE(j.find("cut_region_found")->boolean);
  EXPECT_EQ(j.find("peak_count")->number, 4.0);
  EXPECT_NEAR(j.find("significant_force_n")->number, 9.5, 1e-12);  // (12 + 7) / 2
}

TEST(CliStats, BadFilesAndDatasetsExitTwoWithOneMessage) {
  const auto dir = scratch_dir("stats-errors");
  auto r = run_icesim("stats " + (dir / "missing.h5").string(), dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("missing.h5: no such results file"), std::string::npos) << r.err;
  r = run_icesim("stats --json", dir);
  EXPECT_EQ(r.status, 2);  // no file
  const std::string two = make_results(dir, true);
  r = run_icesim("stats " + two, dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("several ice-force datasets (/ice/hull_wrench_force, "
                       "/ice2/hull_wrench_force); choose one with --force DATASET"),
            std::string::npos)
      << r.err;
  r = run_icesim("stats " + two + " --force /ice2/hull_wrench_force", dir);
  EXPECT_EQ(r.status, 0) << r.err;
  r = run_icesim("stats " + two + " --force /ice/nothing", dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no dataset /ice/nothing"), std::string::npos) << r.err;
  r = run_icesim("stats " + two + " --force /ice/floes_in_starboard --top-fraction 0", dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--top-fraction: expected a number in (0, 1]"), std::string::npos);
  r = run_icesim("stats " + two + " --peak-method max", dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--peak-method: expected events or upcrossing, got max"), std::string::npos);
  // A scenario file is not a results file.
  r = run_icesim("stats " + testing::example("examples/tumbling_body.yaml"), dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("not an HDF5 results file"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace icesim
