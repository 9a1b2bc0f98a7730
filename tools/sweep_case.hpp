#pragma once
// One sweep case as a child process (docs/sweep.md): `icesim run BASE --out DIR/cases/<id> --set
// ...` with its output in DIR/cases/<id>/log.txt, then its statistics in DIR/cases/<id>/stats.json.
// Every file that marks progress is written under a temporary name and renamed, so a case is
// either complete (stats.json exists) or will be redone.
#include <sys/types.h>

#include <string>
#include <vector>

#include "tools/json_value.hpp"
#include "tools/sweep_spec.hpp"

namespace icesim::tools {

struct CaseOutcome {
  std::string status = "pending";  // ok, failed or pending (not run yet)
  std::string error;               // failed: exit status and the last line of log.txt
  double wall_time_s = 0.0;
  JsonValue statistics;  // ok: the statistics object (tools/ice_load_statistics.hpp)
};

std::string case_dir(const std::string& out_dir, const SweepCase& c);
// The path of this program (for the children), read once from /proc/self/exe.
const std::string& self_executable();

// Writes `text` to `path` through `path.tmp-<pid>` and a rename (atomic on one file system).
void write_file_atomic(const std::string& path, const std::string& text);

// Forks and execs the case; returns the child's pid. Removes a stale stats.json/failure.json and
// leftover temporary files first. The child dies with its parent (PR_SET_PDEATHSIG).
pid_t start_case(const SweepSpec& spec, const SweepCase& c, const std::string& out_dir);
// After the child exited with `wait_status`: computes the statistics, writes stats.json (or
// failure.json) and returns the outcome. Never throws for a failed case: the failure is recorded.
CaseOutcome finish_case(const SweepSpec& spec, const SweepCase& c, const std::string& out_dir,
                        int wait_status, double wall_time_s);
// start_case + wait + finish_case.
CaseOutcome run_case(const SweepSpec& spec, const SweepCase& c, const std::string& out_dir);

// What the case directory records: ok (complete stats.json), failed (failure.json) or pending.
CaseOutcome load_case_outcome(const SweepSpec& spec, const SweepCase& c,
                              const std::string& out_dir);

// What a sweep run has to do: every case's outcome so far and the indices still to run.
struct SweepPlan {
  std::vector<CaseOutcome> outcomes;  // one per case of the spec
  std::vector<std::size_t> to_run;
};
// Checks DIR (refused when it holds anything and `resume` is false: core::InputError), validates
// the base scenario with the sweep's overrides, loads finished cases (resume) and selects the
// cases to run (`only`: "id,id,..." or empty for all). Creates DIR.
SweepPlan plan_sweep(const SweepSpec& spec, const std::string& out_dir, bool resume,
                     const std::string& only);

// The record stored in stats.json / failure.json (and sent between MPI ranks).
JsonValue case_record(const SweepCase& c, const CaseOutcome& o);
CaseOutcome outcome_from_record(const JsonValue& record);

}  // namespace icesim::tools
