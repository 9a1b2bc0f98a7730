// icesim sweep end to end on a tiny sweep: a rigid body pushed by a constant force, 4 cases of a
// fraction of a second each, 2 jobs. The "force" statistic is taken from the body's velocity
// (stats: force: /body/twist_linear), which RK4 integrates exactly: |v| = 1 m/s + t F/m, one
// event, so every case's significant force is 1 + T/m with T its duration and m its mass. The
// axes are named speed and hs (like the crab sweep's columns) so that plot_sweep.py has its input.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <sstream>
#include <thread>

#include "tests/tools/cli_harness.hpp"
#include "tools/json_value.hpp"

namespace icesim {
namespace {

namespace fs = std::filesystem;
using testing::read_file;
using testing::run_icesim;
using testing::scratch_dir;

const char* kBase = R"(simulation:
  duration: 1.0
  output_interval: 0.05
  integrator: {method: rk4, step: 0.01}
blocks:
  - type: rigid_body
    name: body
    mass: 2
    inertia: [1, 2, 3]
    velocity: [1, 0, 0]
)";

// `masses`: the hs axis' values (a negative mass makes that case invalid).
fs::path make_sweep(const fs::path& dir, const std::string& masses = "[1, 2]",
                    const std::string& step = "0.01") {
  std::ofstream(dir / "base.yaml") << kBase;
  std::ofstream(dir / "sweep.yaml") << "scenario: base.yaml\n"
                                       "set:\n"
                                       "  blocks.body.force: [1, 0, 0]\n"
                                       "  simulation.integrator.step: "
                                    << step
                                    << "\n"
                                       "stats: {force: /body/twist_linear}\n"
                                       "axes:\n"
                                       "  - {name: speed, key: simulation.duration, id: u, "
                                       "values: [0.5, 1.0]}\n"
                                       "  - {name: hs, key: blocks.body.mass, values: "
                                    << masses << "}\n";
  return dir / "sweep.yaml";
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string l;
  while (std::getline(in, l)) out.push_back(l);
  return out;
}

// "significant_force|status" per case_id, from summary.csv (columns found by the header).
std::map<std::string, std::string> sig_force_by_case(const fs::path& out) {
  auto split = [](const std::string& row) {
    std::vector<std::string> f(1);
    bool quoted = false;
    for (char c : row) {
      if (c == '"') quoted = !quoted;
      if (c == ',' && !quoted)
        f.emplace_back();
      else
        f.back() += c;
    }
    return f;
  };
  const auto rows = lines(read_file((out / "summary.csv").string()));
  const auto header = split(rows.at(0));
  const auto col = [&](const std::string& n) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), n) - header.begin());
  };
  std::map<std::string, std::string> m;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto f = split(rows[i]);
    m[f.at(0)] = f.at(col("significant_force")) + "|" + f.at(col("status"));
  }
  return m;
}

TEST(CliSweep, ListPrintsOneLinePerCaseIdFirst) {
  const auto dir = scratch_dir("sweep-list");
  const auto r = run_icesim("sweep " + make_sweep(dir).string() + " --list", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out,
            "u0.5_hs1 speed=0.5 hs=1\nu0.5_hs2 speed=0.5 hs=2\nu1.0_hs1 speed=1.0 hs=1\n"
            "u1.0_hs2 speed=1.0 hs=2\n");
}

TEST(CliSweep, RunsEveryCaseAndWritesTheSummaryThenResumesOnlyWhatIsMissing) {
  const auto dir = scratch_dir("sweep-run");
  const fs::path out = dir / "out";
  const std::string sweep = make_sweep(dir).string();
  auto r = run_icesim("sweep " + sweep + " --out " + out.string() + " --jobs 2", dir);
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  const auto rows = lines(read_file((out / "summary.csv").string()));
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0],
            "case_id,speed,hs,significant_force,peak_count,max_force,mean_force,wall_time_s,"
            "status,error");
  EXPECT_EQ(sig_force_by_case(out), (std::map<std::string, std::string>{{"u0.5_hs1", "1.5|ok"},
                                                                        {"u0.5_hs2", "1.25|ok"},
                                                                        {"u1.0_hs1", "2|ok"},
                                                                        {"u1.0_hs2", "1.5|ok"}}));
  for (const char* id : {"u0.5_hs1", "u0.5_hs2", "u1.0_hs1", "u1.0_hs2"}) {
    const fs::path c = out / "cases" / id;
    EXPECT_TRUE(fs::exists(c / "results.h5")) << id;
    EXPECT_TRUE(fs::exists(c / "log.txt")) << id;
    const tools::JsonValue j = tools::parse_json(read_file((c / "stats.json").string()));
    const double t = std::stod(j.find("parameters")->find("speed")->text);
    const double m = std::stod(j.find("parameters")->find("hs")->text);
    // RK4 is exact for constant acceleration: only round-off separates it from 1 + T/m.
    EXPECT_NEAR(j.find("statistics")->find("significant_force_n")->number, 1.0 + t / m, 1e-12)
        << id;
  }
  EXPECT_EQ(rows[1].substr(0, rows[1].find(",1,1.5,")), "u0.5_hs1,0.5");  // 1 + 0.5 / 1
  EXPECT_TRUE(fs::exists(out / "summary.h5"));

  // Without --resume the directory is refused.
  r = run_icesim("sweep " + sweep + " --out " + out.string(), dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("already holds files; continue it with --resume"), std::string::npos);

  // Deleting one case's stats.json redoes exactly that case.
  std::map<std::string, fs::file_time_type> before;
  for (const auto& e : fs::directory_iterator(out / "cases"))
    before[e.path().filename()] = fs::last_write_time(e.path() / "results.h5");
  fs::remove(out / "cases" / "u1.0_hs1" / "stats.json");
  r = run_icesim("sweep " + sweep + " --out " + out.string() + " --jobs 2 --resume", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("sweep: 1 cases run"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(out / "cases" / "u1.0_hs1" / "stats.json"));
  for (const auto& [id, t] : before)
    if (id == "u1.0_hs1")
      EXPECT_NE(fs::last_write_time(out / "cases" / id / "results.h5"), t);
    else
      EXPECT_EQ(fs::last_write_time(out / "cases" / id / "results.h5"), t) << id;
  EXPECT_EQ(lines(read_file((out / "summary.csv").string())).size(), 5u);
}

TEST(CliSweep, OnlyRunsTheNamedCases) {
  const auto dir = scratch_dir("sweep-only");
  const fs::path out = dir / "out";
  const std::string sweep = make_sweep(dir).string();
  auto r = run_icesim("sweep " + sweep + " --out " + out.string() + " --only u1.0_hs2", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "cases" / "u1.0_hs2" / "stats.json"));
  EXPECT_FALSE(fs::exists(out / "cases" / "u0.5_hs1"));
  const auto m = sig_force_by_case(out);
  EXPECT_EQ(m.at("u1.0_hs2"), "1.5|ok");
  EXPECT_EQ(m.at("u0.5_hs1"), "|pending");
  r = run_icesim("sweep " + sweep + " --out " + (dir / "o2").string() + " --only u9_hs9", dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--only: no case 'u9_hs9'"), std::string::npos) << r.err;
}

TEST(CliSweep, AFailingCaseIsRecordedAndTheOthersFinish) {
  const auto dir = scratch_dir("sweep-fail");
  const fs::path out = dir / "out";
  auto r = run_icesim(
      "sweep " + make_sweep(dir, "[1, -1]").string() + " --out " + out.string() + " --jobs 2", dir);
  EXPECT_EQ(r.status, 1);
  const auto rows = lines(read_file((out / "summary.csv").string()));
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_NE(rows[2].find("u0.5_hs-1,0.5,-1,,,,,"), std::string::npos) << rows[2];
  EXPECT_NE(rows[2].find(",failed,\"exit status 2: icesim: --set blocks.body.mass=-1: "
                         "blocks[0].mass: expected a positive number, got -1\""),
            std::string::npos)
      << rows[2];
  EXPECT_NE(rows[1].find(",ok,"), std::string::npos);
  EXPECT_NE(rows[3].find(",ok,"), std::string::npos);
  EXPECT_NE(r.err.find("case u0.5_hs-1 failed"), std::string::npos);
}

TEST(CliSweep, KilledWithSigkillThenResumedCompletesWithoutRedoingFinishedCases) {
  const auto dir = scratch_dir("sweep-kill");
  const fs::path out = dir / "out";
  // A smaller step makes each case last long enough to be caught running (about 0.3-1 s).
  const std::string sweep = make_sweep(dir, "[1, 2]", "0.00005").string();
  const std::string bin = ICESIM_BINARY;
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execl(bin.c_str(), bin.c_str(), "sweep", sweep.c_str(), "--out", out.c_str(), "--jobs", "2",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Kill the parent as soon as the first case is complete (others are running then).
  const auto t0 = std::chrono::steady_clock::now();
  auto done = [&] {
    std::size_t n = 0;
    std::error_code ec;
    for (const char* id : {"u0.5_hs1", "u0.5_hs2", "u1.0_hs1", "u1.0_hs2"})
      n += fs::exists(out / "cases" / id / "stats.json", ec);
    return n;
  };
  while (done() == 0 && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  const std::size_t finished = done();
  ASSERT_GE(finished, 1u);
  std::map<std::string, fs::file_time_type> kept;
  for (const char* id : {"u0.5_hs1", "u0.5_hs2", "u1.0_hs1", "u1.0_hs2"})
    if (fs::exists(out / "cases" / id / "stats.json"))
      kept[id] = fs::last_write_time(out / "cases" / id / "stats.json");
  const auto r =
      run_icesim("sweep " + sweep + " --out " + out.string() + " --jobs 2 --resume", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("sweep: " + std::to_string(4 - kept.size()) + " cases run"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(done(), 4u);
  for (const auto& [id, t] : kept)
    EXPECT_EQ(fs::last_write_time(out / "cases" / id / "stats.json"), t) << id << " was redone";
  for (const auto& [id, v] : sig_force_by_case(out)) EXPECT_NE(v.find("|ok"), std::string::npos);
}

TEST(CliSweep, SlurmScriptRunsOneCasePerArrayTask) {
  const auto dir = scratch_dir("sweep-slurm");
  const fs::path out = dir / "out";
  const std::string sweep = make_sweep(dir).string();
  auto r = run_icesim(
      "sweep " + sweep + " --emit-slurm --out " + out.string() + " --set simulation.seed=3", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string script = read_file((out / "sweep.slurm").string());
  EXPECT_EQ(script.rfind("#!/bin/bash\n", 0), 0u);
  EXPECT_NE(script.find("#SBATCH --array=0-3\n"), std::string::npos) << script;
  EXPECT_NE(script.find(" sweep '" + sweep + "' --case-index \"$SLURM_ARRAY_TASK_ID\" --out '" +
                        out.string() + "' --set 'simulation.seed=3'"),
            std::string::npos)
      << script;
  // Task 2 is the third case in --list order: speed 1.0, hs 1.
  r = run_icesim("sweep " + sweep + " --case-index 2 --out " + out.string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "case u1.0_hs1: ok\n");
  EXPECT_TRUE(fs::exists(out / "cases" / "u1.0_hs1" / "stats.json"));
  EXPECT_FALSE(fs::exists(out / "cases" / "u0.5_hs1"));
  r = run_icesim("sweep " + sweep + " --summarize --out " + out.string(), dir);
  EXPECT_EQ(r.status, 1);  // three cases pending
  const auto m = sig_force_by_case(out);
  EXPECT_EQ(m.at("u1.0_hs1"), "2|ok");
  EXPECT_EQ(m.at("u1.0_hs2"), "|pending");
  r = run_icesim("sweep " + sweep + " --case-index 4 --out " + out.string(), dir);
  EXPECT_EQ(r.status, 2);
}

TEST(CliSweep, MpiRunMatchesTheLocalSummary) {
#ifndef ICESIM_MPIEXEC
  GTEST_SKIP() << "built without MPI";
#else
  const auto dir = scratch_dir("sweep-mpi");
  const std::string sweep = make_sweep(dir).string();
  // CI runs as root; OpenMPI refuses that unless told. Under ASan, OpenMPI's own allocations at
  // MPI_Finalize (about 120 kB per rank, none from icesim, partly in unloaded MCA modules that a
  // suppression file cannot name) are reported as leaks: LeakSanitizer is off for the ranks only.
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  const std::string cmd = std::string("ASAN_OPTIONS=detect_leaks=0 ") + ICESIM_MPIEXEC +
                          " --allow-run-as-root --oversubscribe -n 3 " + ICESIM_BINARY + " sweep " +
                          sweep + " --mpi --out " + (dir / "mpi").string() + " >" +
                          (dir / "mpi.out").string() + " 2>&1";
  const int raw = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0) << read_file((dir / "mpi.out").string());
  // The same rows as the local path gives (CliSweep.RunsEveryCase...): 1 + T/m per case.
  const std::map<std::string, std::string> expected = {{"u0.5_hs1", "1.5|ok"},
                                                       {"u0.5_hs2", "1.25|ok"},
                                                       {"u1.0_hs1", "2|ok"},
                                                       {"u1.0_hs2", "1.5|ok"}};
  EXPECT_EQ(sig_force_by_case(dir / "mpi"), expected);
  EXPECT_TRUE(fs::exists(dir / "mpi" / "summary.h5"));
#endif
}

TEST(CliSweep, PlotScriptWritesThePngs) {
  if (std::system("/usr/bin/python3 -c 'import matplotlib, h5py, numpy' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "/usr/bin/python3 lacks matplotlib, h5py or numpy";
  const auto dir = scratch_dir("sweep-plot");
  const fs::path out = dir / "out";
  auto r = run_icesim("sweep " + make_sweep(dir).string() + " --out " + out.string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string cmd = "/usr/bin/python3 " + std::string(ICESIM_SOURCE_DIR) +
                          "/tools/plot_sweep.py " + out.string() + " >" +
                          (dir / "plot.out").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read_file((dir / "plot.out").string());
  EXPECT_TRUE(fs::exists(out / "plots" / "significant_force_vs_speed.png"));
  // No concentration or floe-count columns in this sweep: that figure is skipped, said so.
  EXPECT_FALSE(fs::exists(out / "plots" / "median_floes_vs_concentration.png"));
  EXPECT_NE(read_file((dir / "plot.out").string()).find("skipped"), std::string::npos);
}

}  // namespace
}  // namespace icesim
