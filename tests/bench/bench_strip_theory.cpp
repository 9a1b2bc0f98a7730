// Throughput of the 2-D Frank close-fit solver and of STF strip theory over a small hull.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "hydro/frank_close_fit.hpp"
#include "hydro/strip_theory.hpp"

namespace {

using namespace icesim::hydro;

void BM_FrankSolve(benchmark::State& state) {
  const int panels = static_cast<int>(state.range(0));
  std::vector<double> y, z;
  for (int i = 0; i <= 32; ++i) {
    const double t = 0.5 * std::numbers::pi * i / 32;
    y.push_back(5.0 * std::sin(t));
    z.push_back(-4.0 * std::cos(t));
  }
  z.back() = 0.0;
  FrankCloseFit f(y, z, FrankParams{panels});
  double w = 0.3;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.solve(w, 1025.0, 9.81));
    w = w < 2.0 ? w + 0.01 : 0.3;
  }
  state.counters["section_solves_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FrankSolve)->Arg(16)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond);

void BM_StripTheory(benchmark::State& state) {
  BodyPlan plan;
  const double l = 63.0, b = 11.2, t = 3.8;
  for (int i = 0; i < 21; ++i) {
    Station s;
    s.x_m = l * i / 20.0;
    const double xi = 2.0 * s.x_m / l - 1.0;
    for (int k = 0; k <= 8; ++k) {
      const double zz = 1.5 * t * k / 8.0, zp = std::max(0.0, (t - zz) / t);
      s.z_m.push_back(zz);
      s.y_m.push_back(0.5 * b * (1.0 - xi * xi) * (1.0 - zp * zp));
    }
    plan.stations.push_back(s);
  }
  LoadingCondition load;
  load.draught_m = t;
  load.kg_m = 4.5;
  StripTheoryParams p;
  for (int i = 0; i < 20; ++i) p.frequencies_rad_s.push_back(0.2 + 0.08 * i);
  p.headings_rad = {std::numbers::pi, 0.75 * std::numbers::pi};
  p.forward_speed_m_s = static_cast<double>(state.range(0));
  p.frank.hull_panels = 20;
  for (auto _ : state) benchmark::DoNotOptimize(run_strip_theory(plan, load, p));
  const double solves_per_run = 19.0 * 20.0 * (p.forward_speed_m_s > 0 ? 3.0 : 1.0);
  state.counters["section_solves_per_s"] =
      benchmark::Counter(solves_per_run * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StripTheory)->Arg(0)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
