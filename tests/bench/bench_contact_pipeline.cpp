// Contact pipeline throughput: a packed field in calm water (ice/contact_benchmark), reported as
// floe-steps per core-second at N = 1000 and N = 100 000 (fewer steps) at 70 % concentration,
// with the time split between pose, broadphase, narrowphase + laws, reduction, history commit and
// integration. Each case runs once (field generation is outside the timed loop).
#include <benchmark/benchmark.h>

#include <iostream>

#include "ice/contact_benchmark.hpp"

namespace {

void contact_field(benchmark::State& state) {
  const auto floes = static_cast<std::size_t>(state.range(0));
  const auto steps = static_cast<std::size_t>(state.range(1));
  const int threads = static_cast<int>(state.range(2));
  for (auto _ : state) {
    const icesim::ice::ContactBenchmarkResult r =
        icesim::ice::run_contact_benchmark(floes, 0.7, steps, threads);
    state.SetIterationTime(r.wall_s);
    state.counters["floe_steps_per_core_s"] = r.floe_steps_per_core_s;
    state.counters["ns_per_floe_step"] = r.ns_per_floe_step;
    state.counters["contacts_per_step"] = r.mean_contacts;
    std::cout << r.report() << std::flush;
  }
}

}  // namespace

BENCHMARK(contact_field)
    ->Args({1000, 400, 1})
    ->Args({100000, 8, 1})
    ->Args({1000, 400, 2})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
