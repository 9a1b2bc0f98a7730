// icesim bench cable --nodes N [--seconds S] [--settle T] [--method M] [--step DT] [--rtol R]
//   [--atol A] [--atol-velocity AV] [--max-step H] [--max-order Q] [--bending-stiffness EI]
//   [--dq-band] [--no-reference] [--evaluate-stage-rhs] [--jacobian-refresh K]
// icesim bench contact --floes N --concentration C [--steps S] [--settle K] [--threads T]
// Throughput benchmarks of the hot loops, printed as figures (never asserted in tests).
#include <cmath>
#include <cstdio>
#include <iostream>

#include "gear/cable_benchmark.hpp"
#include "ice/contact_benchmark.hpp"
#include "tools/cli.hpp"
#include "tools/options.hpp"

namespace icesim::tools {

namespace {

int bench_cable(const std::vector<std::string>& args) {
  Options opt(
      args,
      {"--nodes", "--seconds", "--settle", "--method", "--step", "--rtol", "--atol",
       "--atol-velocity", "--max-step", "--max-order", "--bending-stiffness", "--jacobian-refresh"},
      {"--dq-band", "--no-reference", "--evaluate-stage-rhs"});
  if (!opt.positional().empty())
    throw UsageError{"unexpected argument '" + opt.positional()[0] + "'"};
  const long segments = opt.integer("--nodes", 100);
  const double seconds = opt.number("--seconds", 10.0);
  if (segments < 2 || segments > 100000) throw UsageError{"--nodes: expected 2 to 100000 segments"};
  if (!(seconds > 0)) throw UsageError{"--seconds: expected a positive simulated duration"};
  // Untimed settling before the timed run (0: the timed run starts from the release).
  const double settle = opt.number("--settle", gear::kDefaultSettle_s);
  if (!(settle >= 0)) throw UsageError{"--settle: expected a non-negative duration in seconds"};
  const double step = opt.number("--step", 0.0);
  if (step < 0) throw UsageError{"--step: expected a positive step in seconds"};
  gear::CableBenchmarkOptions o;
  // The fixed-step options without --method select the fixed-step IMEX method (the default
  // before the adaptive one): --step DT is its step, as before.
  const bool fixed_options =
      step > 0 || opt.has("--jacobian-refresh") || opt.flag("--evaluate-stage-rhs");
  o.method = opt.value("--method", fixed_options ? "imex_ark324" : o.method);
  o.step_s = step;
  o.max_step_s = opt.number("--max-step", 0.0);
  if (o.max_step_s < 0) throw UsageError{"--max-step: expected a positive step in seconds"};
  const long order = opt.integer("--max-order", 0);
  if (order < 0 || order > 5) throw UsageError{"--max-order: expected 1 to 5 (0: the default)"};
  o.max_order = static_cast<int>(order);
  o.settle_s = settle;
  o.reference = !opt.flag("--no-reference");
  o.block_stage_solvers = !opt.flag("--dq-band");
  o.deduce_implicit_rhs = !opt.flag("--evaluate-stage-rhs");
  const long refresh = opt.integer("--jacobian-refresh", 5);
  if (refresh != 0 && (refresh < 2 || refresh > 100))
    throw UsageError{"--jacobian-refresh: expected 0 (never) or 2 to 100"};
  o.jacobian_refresh_iteration = static_cast<int>(refresh);
  // 0: the method's default (gear/cable_benchmark.hpp).
  o.relative_tolerance = opt.number("--rtol", 0.0);
  o.absolute_tolerance = opt.number("--atol", 0.0);
  o.velocity_absolute_tolerance = opt.number("--atol-velocity", 0.0);
  if (opt.has("--rtol") && !(o.relative_tolerance >= 1e-14 && o.relative_tolerance <= 0.1))
    throw UsageError{"--rtol: expected 1e-14 to 0.1"};
  if (opt.has("--atol") && !(o.absolute_tolerance >= 1e-16 && o.absolute_tolerance <= 1.0))
    throw UsageError{"--atol: expected 1e-16 to 1"};
  if (opt.has("--atol-velocity") &&
      !(o.velocity_absolute_tolerance >= 1e-16 && o.velocity_absolute_tolerance <= 1.0))
    throw UsageError{"--atol-velocity: expected 1e-16 to 1"};
  o.bending_stiffness_n_m2 = opt.number("--bending-stiffness", 0.0);
  if (!(o.bending_stiffness_n_m2 >= 0 && std::isfinite(o.bending_stiffness_n_m2)))
    throw UsageError{"--bending-stiffness: expected a non-negative EI in N m^2"};
  gear::run_cable_benchmark(static_cast<int>(segments), seconds, std::cout, o);
  return 0;
}

int bench_contact(const std::vector<std::string>& args) {
  Options opt(args, {"--floes", "--concentration", "--steps", "--settle", "--threads"}, {});
  if (!opt.positional().empty())
    throw UsageError{"unexpected argument '" + opt.positional()[0] + "'"};
  const long floes = opt.integer("--floes", 1000);
  const double c = opt.number("--concentration", 0.7);
  const long steps = opt.integer("--steps", 200);
  const long settle = opt.integer("--settle", static_cast<long>(ice::kDefaultContactSettleSteps));
  const long threads = opt.integer("--threads", 1);
  if (floes < 2 || floes > 1000000) throw UsageError{"--floes: expected 2 to 1000000"};
  if (!(c >= 0.1 && c <= 0.9)) throw UsageError{"--concentration: expected 0.1 to 0.9"};
  if (steps < 1) throw UsageError{"--steps: expected a positive whole number"};
  if (settle < 0 || settle > 10000000)
    throw UsageError{"--settle: expected a whole number of untimed steps, 0 to 10000000"};
  if (threads < 1 || threads > 256) throw UsageError{"--threads: expected 1 to 256"};
  const ice::ContactBenchmarkResult r = ice::run_contact_benchmark(
      static_cast<std::size_t>(floes), c, static_cast<std::size_t>(steps),
      static_cast<int>(threads), static_cast<std::size_t>(settle));
  std::cout << r.report();
  return 0;
}

}  // namespace

int command_bench(const std::vector<std::string>& args) {
  if (args.empty()) throw UsageError{"expected a benchmark name: cable or contact"};
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (args[0] == "cable") return bench_cable(rest);
  if (args[0] == "contact") return bench_contact(rest);
  throw UsageError{"unknown benchmark '" + args[0] + "' (available: cable, contact)"};
}

}  // namespace icesim::tools
