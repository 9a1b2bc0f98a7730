// icesim bench cable --nodes N [--seconds S]
// Throughput benchmarks of the hot loops, printed as figures (never asserted in tests).
#include <cstdio>
#include <iostream>

#include "gear/cable_benchmark.hpp"
#include "tools/cli.hpp"
#include "tools/options.hpp"

namespace icesim::tools {

namespace {

int bench_cable(const std::vector<std::string>& args) {
  Options opt(args, {"--nodes", "--seconds"}, {});
  if (!opt.positional().empty())
    throw UsageError{"unexpected argument '" + opt.positional()[0] + "'"};
  const long segments = opt.integer("--nodes", 100);
  const double seconds = opt.number("--seconds", 10.0);
  if (segments < 2 || segments > 100000) throw UsageError{"--nodes: expected 2 to 100000 segments"};
  if (!(seconds > 0)) throw UsageError{"--seconds: expected a positive simulated duration"};
  gear::run_cable_benchmark(static_cast<int>(segments), seconds, std::cout);
  return 0;
}

}  // namespace

int command_bench(const std::vector<std::string>& args) {
  if (args.empty()) throw UsageError{"expected a benchmark name: cable"};
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (args[0] == "cable") return bench_cable(rest);
  throw UsageError{"unknown benchmark '" + args[0] + "' (available: cable)"};
}

}  // namespace icesim::tools
