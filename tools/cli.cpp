#include "tools/cli.hpp"

#include <cstdio>
#include <iostream>
#include <map>

#include "core/errors.hpp"

namespace icesim::tools {

std::string version_string() { return ICESIM_VERSION; }
std::string git_hash() { return ICESIM_GIT_HASH; }

namespace {

struct Command {
  int (*run)(const std::vector<std::string>&);
  const char* summary;
};

const std::map<std::string, Command>& commands() {
  static const std::map<std::string, Command> c = {
      {"run", {command_run, "run a scenario and write DIR/results.h5"}},
      {"bench",
       {command_bench,
        "throughput benchmarks: bench cable --nodes N [--seconds S] [--settle T] [--method M] "
        "[--step DT] [--rtol R] [--atol A] [--atol-velocity AV] [--max-step H] [--max-order Q] "
        "[--bending-stiffness EI] [--dq-band] [--no-reference] [--evaluate-stage-rhs] "
        "[--jacobian-refresh K] (default cvode_bdf, adaptive; --step DT: imex_ark324 at DT; "
        "timed after T s of untimed settling, default 10); "
        "bench contact --floes N ..."}},
      {"check", {command_check, "validate a scenario and print it fully resolved; runs nothing"}},
      {"hydro",
       {command_hydro,
        "hydrodynamic databases: hydro fit (radiation models), hydro strip (strip theory)"}},
      {"ice-field", {command_ice_field, "generate a broken-ice floe field (CSV or HDF5)"}},
      {"stats",
       {command_stats, "ice-load statistics of a results file (significant force, peaks)"}},
      {"sweep", {command_sweep, "run a parameter sweep (local processes, MPI or Slurm)"}},
      {"water-entry",
       {command_water_entry, "the gear's water-entry distribution and its critical rectangle"}},
      {"waves", {command_waves, "synthesise a JONSWAP/PM wave elevation series (HDF5 or CSV)"}},
  };
  return c;
}

void print_help() {
  std::printf(
      "icesim %s: time-domain simulation of ships in broken ice and waves\n\n"
      "usage: icesim <command> [options]\n\n"
      "commands:\n",
      version_string().c_str());
  for (const auto& [name, c] : commands()) std::printf("  %-10s %s\n", name.c_str(), c.summary);
  std::printf(
      "\n"
      "  icesim run FILE [--out DIR] [--set key.path=value]... [--quiet]\n"
      "  icesim check FILE [--set key.path=value]...\n"
      "  icesim waves --spectrum jonswap|pm --hs H (--tp T | --tz T | --t1 T) [--gamma G]\n"
      "               [--duration S] [--dt S] [--seed N] [--depth H] [--components N] [--out "
      "FILE]\n"
      "  icesim ice-field --width W --length L --concentration C --size S [--size-spread F]\n"
      "                   --thickness T [--thickness-spread F] [--seed N] --out FILE\n"
      "  icesim hydro fit (--wamit ROOT | --database FILE) [--out FILE] [--max-order N]\n"
      "  icesim hydro strip --sections FILE --condition FILE [--speed U] [--headings DEG,...]\n"
      "               [--frequencies W0:W1:N] [--wamit ROOT] [--mesh FILE] --out FILE\n"
      "  icesim stats RESULTS.h5 [--top-fraction F] [--json] [--force DATASET]\n"
      "               [--cut-region NAME] [--peak-method events|upcrossing] [--threshold N]\n"
      "  icesim sweep FILE --list\n"
      "  icesim sweep FILE [--out DIR] [--jobs N] [--resume] [--only ID,...] [--set k=v]...\n"
      "  mpirun -n K icesim sweep FILE --mpi [--out DIR] [--resume]\n"
      "  icesim sweep FILE --emit-slurm [--out DIR] | --case-index I [--out DIR] | --summarize\n"
      "  icesim water-entry RESULTS.h5 [--cable NAME] [--after T] [--fraction F] [--bins N]\n"
      "               [--json]\n"
      "  icesim bench cable --nodes N [--seconds S] [--settle T] [--method M] [--step DT]\n"
      "               [--dq-band] [--no-reference]\n"
      "               [--rtol R] [--atol A] [--atol-velocity AV] [--max-step H] [--max-order Q]\n"
      "               [--bending-stiffness EI] [--evaluate-stage-rhs] [--jacobian-refresh K]\n"
      "               (default method cvode_bdf with adaptive steps; --step DT alone: the\n"
      "               fixed-step imex_ark324 at DT; timed after T s, default 10, of untimed\n"
      "               settling from the straight line, 0: from the release)\n"
      "  icesim bench contact --floes N --concentration C [--steps S] [--settle K] [--threads T]\n"
      "               (timed after K untimed steps, default 100; the report says when the pack\n"
      "               was still settling while timed)\n\n"
      "options:\n"
      "  --help     this text        --version  the version and git revision\n\n"
      "Exit status: 0 success, 2 invalid input, 1 a run that failed.\n"
      "Scenario keys: docs/scenario.md. Results layout: docs/results.md.\n"
      "Statistics: docs/statistics.md. Sweeps: docs/sweep.md.\n");
}

}  // namespace

int run_cli(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    print_help();
    return 2;
  }
  const std::string cmd = args.front();
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    print_help();
    return 0;
  }
  if (cmd == "--version") {
    std::printf("icesim %s (git %s)\n", version_string().c_str(), git_hash().c_str());
    return 0;
  }
  auto it = commands().find(cmd);
  if (it == commands().end()) {
    std::fprintf(stderr, "icesim: unknown command '%s' (see icesim --help)\n", cmd.c_str());
    return 2;
  }
  args.erase(args.begin());
  try {
    return it->second.run(args);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "icesim %s: %s (see icesim --help)\n", cmd.c_str(), e.message.c_str());
    return 2;
  } catch (const core::InputError& e) {
    std::fprintf(stderr, "icesim: %s\n", e.what());
    return 2;
  } catch (const core::RunError& e) {
    std::fprintf(stderr, "icesim: run failed: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "icesim: internal error: %s\n", e.what());
    return 1;
  }
}

}  // namespace icesim::tools
