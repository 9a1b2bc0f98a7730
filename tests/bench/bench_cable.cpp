// Cable throughput: a 100 m pot line of N segments hanging in regular waves, the benchmark's
// default method (adaptive cvode_bdf, order <= 2, with the cable's own block solver;
// gear/cable_benchmark.cpp), timed after the default untimed settling (10 s simulated). Reports
// node-steps per second and the real-time factor of the timed run as counters; the iteration
// time also includes the settling.
#include <benchmark/benchmark.h>

#include <sstream>

#include "gear/cable_benchmark.hpp"

static void BM_CableInWaves(benchmark::State& state) {
  const int segments = static_cast<int>(state.range(0));
  double node_steps = 0.0, rtf = 0.0;
  for (auto _ : state) {
    std::ostringstream quiet;
    icesim::gear::CableBenchmarkOptions o;
    o.reference = false;  // throughput only
    const auto r = icesim::gear::run_cable_benchmark(segments, 2.0, quiet, o);
    node_steps = r.node_steps_per_s;
    rtf = r.real_time_factor;
  }
  state.counters["node_steps_per_s"] = node_steps;
  state.counters["real_time_factor"] = rtf;
}
BENCHMARK(BM_CableInWaves)->Arg(25)->Arg(50)->Arg(100)->Arg(200)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
