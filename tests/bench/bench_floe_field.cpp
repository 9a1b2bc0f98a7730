// Floe-field generation throughput: floes generated per second for fields of about 1000 and
// 100 000 floes (10 m +/- 20 % floes, 0.5 m thick, at 50 % and 90 % concentration).
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "ice/floe_field_generator.hpp"

namespace {

void BM_GenerateFloeField(benchmark::State& state) {
  const auto target_floes = static_cast<double>(state.range(0));
  icesim::ice::FloeFieldParams p;
  p.concentration = static_cast<double>(state.range(1)) / 100.0;
  p.floe_size_m = 10.0;
  p.size_spread = 0.2;
  // Mean floe area for D uniform in D0 (1 +/- s): (pi/4) D0^2 (1 + s^2/3).
  const double mean_area = 0.25 * std::numbers::pi * 100.0 * (1.0 + 0.04 / 3.0);
  p.width_m = p.length_m = std::sqrt(target_floes * mean_area / p.concentration);
  std::size_t floes = 0;
  int newton = 0;
  for (auto _ : state) {
    const auto g = icesim::ice::generate_floe_field(p);
    benchmark::DoNotOptimize(g.field.all_x_m().data());
    floes += g.stats.floe_count;
    newton = g.stats.newton_iterations;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(floes));
  state.counters["floes"] = static_cast<double>(floes) / static_cast<double>(state.iterations());
  state.counters["newton_iterations"] = newton;
  state.counters["floes_per_s"] =
      benchmark::Counter(static_cast<double>(floes), benchmark::Counter::kIsRate);
}

BENCHMARK(BM_GenerateFloeField)->Args({1000, 50})->Args({1000, 90})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GenerateFloeField)
    ->Args({100000, 50})
    ->Args({100000, 90})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
