#include "tools/sweep_case.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/errors.hpp"
#include "core/scenario.hpp"
#include "tools/cli.hpp"
#include "tools/ice_load_series.hpp"
#include "tools/sweep_stop.hpp"

namespace icesim::tools {

namespace fs = std::filesystem;

std::string case_dir(const std::string& out_dir, const SweepCase& c) {
  return (fs::path(out_dir) / "cases" / c.id).string();
}

const std::string& self_executable() {
  static const std::string path = [] {
    std::error_code ec;
    const fs::path p = fs::read_symlink("/proc/self/exe", ec);
    if (ec) throw core::RunError("cannot read /proc/self/exe: " + ec.message());
    return p.string();
  }();
  return path;
}

void write_file_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw core::RunError("cannot write " + tmp);
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw core::RunError("cannot rename " + tmp + " to " + path + ": " + ec.message());
}

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string last_line(const std::string& path) {
  std::istringstream in(read_text(path));
  std::string line, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  return last;
}

}  // namespace

pid_t start_case(const SweepSpec& spec, const SweepCase& c, const std::string& out_dir) {
  const std::string dir = case_dir(out_dir, c);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw core::RunError("cannot create " + dir + ": " + ec.message());
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n == "stats.json" || n == "failure.json" || n.find(".tmp-") != std::string::npos)
      fs::remove(e.path(), ec);
  }
  // Everything the child needs is prepared before fork: it only execs.
  std::vector<std::string> args = {self_executable(), "run", spec.scenario,
                                   "--out",           dir,   "--quiet"};
  for (const std::string& s : spec.set) args.insert(args.end(), {"--set", s});
  for (const std::string& s : c.overrides) args.insert(args.end(), {"--set", s});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string log = (fs::path(dir) / "log.txt").string();
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw core::RunError(std::string("fork failed: ") + std::strerror(errno));
  if (pid == 0) {
    // The child dies with the sweep (even kill -9 of the parent): no orphan writes into DIR.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int null = ::open("/dev/null", O_RDONLY);
    if (fd < 0 || null < 0) ::_exit(127);
    ::dup2(null, 0);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

CaseOutcome finish_case(const SweepSpec& spec, const SweepCase& c, const std::string& out_dir,
                        int wait_status, double wall_time_s) {
  const std::string dir = case_dir(out_dir, c);
  CaseOutcome o;
  o.wall_time_s = wall_time_s;
  const std::string results = (fs::path(dir) / "results.h5").string();
  if (WIFEXITED(wait_status) && WEXITSTATUS(wait_status) == 0) {
    try {
      const IceLoadSeries s = read_ice_load_series(results, spec.force_dataset);
      o.statistics = statistics_json(compute_ice_load_statistics(s, spec.stats), s, spec.stats);
      o.status = "ok";
    } catch (const std::exception& e) {
      o.status = "failed";
      o.error = std::string("stats: ") + e.what();
    }
  } else {
    o.status = "failed";
    o.error = WIFEXITED(wait_status) ? "exit status " + std::to_string(WEXITSTATUS(wait_status))
                                     : "killed by signal " + std::to_string(WTERMSIG(wait_status));
    const std::string line = last_line((fs::path(dir) / "log.txt").string());
    if (!line.empty()) o.error += ": " + line;
  }
  write_file_atomic((fs::path(dir) / (o.status == "ok" ? "stats.json" : "failure.json")).string(),
                    to_json(case_record(c, o)) + "\n");
  return o;
}

CaseOutcome run_case(const SweepSpec& spec, const SweepCase& c, const std::string& out_dir) {
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = start_case(spec, c, out_dir);
  track_child(pid);  // a SIGTERM to this process is forwarded to the case
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw core::RunError("waitpid failed");
  }
  untrack_child(pid);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return finish_case(spec, c, out_dir, status, wall);
}

CaseOutcome load_case_outcome(const SweepSpec&, const SweepCase& c, const std::string& out_dir) {
  const fs::path dir = case_dir(out_dir, c);
  std::error_code ec;
  for (const char* name : {"stats.json", "failure.json"}) {
    const fs::path p = dir / name;
    if (!fs::is_regular_file(p, ec)) continue;
    // stats.json counts only beside its results.h5 (deleting either redoes the case).
    if (std::string(name) == "stats.json" && !fs::is_regular_file(dir / "results.h5", ec)) continue;
    try {
      CaseOutcome o = outcome_from_record(parse_json(read_text(p.string())));
      if ((o.status == "ok") == (std::string(name) == "stats.json")) return o;
    } catch (const std::exception&) {
      // Unreadable: treated as not done.
    }
  }
  return {};
}

SweepPlan plan_sweep(const SweepSpec& spec, const std::string& out_dir, bool resume,
                     const std::string& only) {
  std::error_code ec;
  if (!resume && fs::exists(out_dir, ec) && !fs::is_empty(out_dir, ec))
    throw core::InputError(out_dir +
                           ": the output directory already holds files; continue it with --resume "
                           "or choose another --out");
  // The base scenario with the sweep-wide overrides must be valid: otherwise every case fails.
  core::load_scenario(spec.scenario, spec.set, block_catalog());
  fs::create_directories(fs::path(out_dir) / "cases", ec);
  if (ec) throw core::RunError("cannot create " + out_dir + ": " + ec.message());
  SweepPlan plan;
  plan.outcomes.resize(spec.cases.size());
  if (resume)
    for (const SweepCase& c : spec.cases)
      plan.outcomes[c.index] = load_case_outcome(spec, c, out_dir);
  std::vector<std::size_t> wanted;
  if (only.empty()) {
    for (const SweepCase& c : spec.cases) wanted.push_back(c.index);
  } else {
    wanted = select_cases(spec, only);
  }
  for (std::size_t i : wanted)
    if (plan.outcomes[i].status != "ok") plan.to_run.push_back(i);
  return plan;
}

JsonValue case_record(const SweepCase& c, const CaseOutcome& o) {
  JsonValue j = JsonValue::object();
  j.set("case_id", JsonValue::of(c.id));
  j.set("case_index", JsonValue::of(static_cast<double>(c.index)));
  JsonValue p = JsonValue::object();
  for (const auto& [n, v] : c.parameters) p.set(n, JsonValue::of(v));
  j.set("parameters", std::move(p));
  j.set("status", JsonValue::of(o.status));
  j.set("error", JsonValue::of(o.error));
  j.set("wall_time_s", JsonValue::of(o.wall_time_s));
  j.set("statistics", o.statistics);
  return j;
}

CaseOutcome outcome_from_record(const JsonValue& record) {
  CaseOutcome o;
  const JsonValue* status = record.find("status");
  if (!status || status->kind != JsonValue::Kind::kString)
    throw std::runtime_error("case record without status");
  o.status = status->text;
  if (const JsonValue* e = record.find("error")) o.error = e->text;
  if (const JsonValue* w = record.find("wall_time_s")) o.wall_time_s = w->number;
  if (const JsonValue* s = record.find("statistics")) o.statistics = *s;
  if (o.status == "ok" && o.statistics.kind != JsonValue::Kind::kObject)
    throw std::runtime_error("ok case record without statistics");
  return o;
}

}  // namespace icesim::tools
