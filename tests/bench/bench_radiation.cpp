// Radiation benchmarks: state-space memory-force evaluations per second for a fitted 6 x 6
// database, and the time to identify the models of that database from B(w).
#include <benchmark/benchmark.h>

#include <vector>

#include "hydro/radiation_fit.hpp"
#include "hydro/radiation_state_space.hpp"
#include "tests/hydro/synthetic_radiation.hpp"

namespace {

using icesim::hydro::HydroDatabase;
using icesim::hydro::testing::KernelTerm;
using icesim::hydro::testing::SyntheticKernel;

// A ship-like 6 x 6 database: two-term kernels on the diagonal, one-term couplings for the pairs
// that couple at zero speed for a port-starboard symmetric hull (1-3, 1-5, 3-5, 2-4, 2-6, 4-6).
HydroDatabase ship_database() {
  struct Pair {
    int i, j;
    SyntheticKernel k;
  };
  const std::vector<Pair> pairs = {
      {0, 0, {{{2.0e5, 0.3, 0.6}, {1.0e5, 0.8, 1.5}}}},
      {1, 1, {{{1.5e6, 0.5, 0.9}, {5.0e5, 0.2, 0.4}}}},
      {2, 2, {{{3.0e6, 0.6, 1.1}, {1.2e6, 0.25, 0.5}}}},
      {3, 3, {{{2.0e6, 0.4, 0.8}, {8.0e5, 0.9, 1.6}}}},
      {4, 4, {{{4.0e8, 0.7, 1.3}, {1.0e8, 0.3, 0.6}}}},
      {5, 5, {{{3.0e8, 0.5, 0.9}, {1.0e8, 0.2, 0.45}}}},
      {0, 2, {{{-1.0e4, 0.6, 1.0}}}},
      {0, 4, {{{-5.0e5, 0.5, 0.9}}}},
      {2, 4, {{{-3.0e6, 0.6, 1.2}}}},
      {1, 3, {{{2.0e5, 0.5, 0.9}}}},
      {1, 5, {{{4.0e6, 0.4, 0.8}}}},
      {3, 5, {{{-1.0e5, 0.5, 1.0}}}},
  };
  HydroDatabase db;
  db.omega_rad_s = icesim::hydro::testing::frequency_grid(0.05, 6.0, 120);
  for (double w : db.omega_rad_s) {
    icesim::core::Mat6 a = icesim::core::Mat6::Identity() * 1e6, b = icesim::core::Mat6::Zero();
    for (const auto& p : pairs) {
      b(p.i, p.j) = b(p.j, p.i) = p.k.damping(w);
      a(p.i, p.j) = a(p.j, p.i) = a(p.i, p.j) + p.k.added_mass_minus_inf(w);
    }
    db.added_mass.push_back(a);
    db.radiation_damping.push_back(b);
  }
  db.has_added_mass_inf = true;
  db.added_mass_inf = icesim::core::Mat6::Identity() * 1e6;
  db.set_headings({});
  return db;
}

void BM_FitDatabase6x6(benchmark::State& state) {
  const HydroDatabase base = ship_database();
  std::size_t states = 0, pairs = 0;
  for (auto _ : state) {
    HydroDatabase db = base;
    const auto models = icesim::hydro::fit_radiation_models(db);
    pairs = models.size();
    states = 0;
    for (const auto& m : models) states += static_cast<std::size_t>(m.order());
    benchmark::DoNotOptimize(models.data());
  }
  state.counters["pairs"] = static_cast<double>(pairs);
  state.counters["states"] = static_cast<double>(states);
}
BENCHMARK(BM_FitDatabase6x6)->Unit(benchmark::kMillisecond);

void BM_StateSpaceEvaluate6x6(benchmark::State& state) {
  HydroDatabase db = ship_database();
  const auto models = icesim::hydro::fit_radiation_models(db);
  const icesim::hydro::RadiationStateSpace ss(models);
  std::vector<double> z(ss.state_size(), 0.01), dz(ss.state_size());
  icesim::core::Vec6 v;
  v << 1.0, 0.1, 0.2, 0.01, 0.02, 0.03;
  for (auto _ : state) {
    ss.derivatives(z, v, dz);
    const icesim::core::Vec6 mu = ss.output(z);
    benchmark::DoNotOptimize(mu.data());
    benchmark::DoNotOptimize(dz.data());
    benchmark::ClobberMemory();
  }
  // One item = one evaluation of all derivatives and the 6 memory forces.
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
  state.counters["pairs"] = static_cast<double>(ss.num_pairs());
  state.counters["states"] = static_cast<double>(ss.state_size());
}
BENCHMARK(BM_StateSpaceEvaluate6x6);

}  // namespace

BENCHMARK_MAIN();
