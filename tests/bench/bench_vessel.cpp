// Vessel benchmarks: right-hand-side evaluations per second of the Cummins vessel block (outputs
// + derivatives, as the integrator calls them) in calm water and in a 200-component irregular
// sea, and the wave-excitation sum alone (component-evaluations per second).
#include <benchmark/benchmark.h>

#include <vector>

#include "core/system.hpp"
#include "hydro/sea_state.hpp"
#include "tests/vessel/synthetic_ship.hpp"
#include "vessel/cummins_vessel_block.hpp"

namespace {

using namespace icesim;

std::shared_ptr<hydro::SeaState> irregular_sea(std::size_t n) {
  hydro::WaveSpectrumParams sp;
  sp.hs_m = 3.0;
  sp.period_s = 9.0;
  hydro::RealisationParams rp;
  rp.components = n;
  rp.seed = 3;
  rp.direction_rad = 2.5;
  return std::make_shared<hydro::SeaState>(sp, rp, hydro::SeaEnvironment{});
}

void run_rhs(benchmark::State& state, std::shared_ptr<const core::WaterKinematics> sea) {
  vessel::VesselParams p = vessel::testing::synthetic_ship_params();
  p.speed_control.enabled = true;
  p.speed_control.set_speed_m_s = 4.0;
  p.heading_control.enabled = true;
  core::System sys;
  sys.add(std::make_unique<vessel::CumminsVesselBlock>("ship", p, sea));
  sys.finalize();
  std::vector<double> x(sys.state_size()), dx(sys.state_size());
  sys.initial_state(x);
  x[6] = 3.0;
  double t = 0.0;
  for (auto _ : state) {
    sys.evaluate(t, t, 0.01, x, dx);
    benchmark::DoNotOptimize(dx.data());
    t += 0.01;
  }
  state.counters["rhs_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_VesselRhsCalm(benchmark::State& s) { run_rhs(s, nullptr); }
void BM_VesselRhsIrregularSea200(benchmark::State& s) { run_rhs(s, irregular_sea(200)); }

void BM_WaveExcitation(benchmark::State& state) {
  const auto sea = irregular_sea(static_cast<std::size_t>(state.range(0)));
  const auto db = vessel::testing::synthetic_ship_database();
  const vessel::WaveExcitation ex(*db, sea->components());
  double t = 0.0;
  for (auto _ : state) {
    double eta = 0;
    benchmark::DoNotOptimize(ex.force(t, 3.0 * t, 1.0, 0.2, 3.0, &eta));
    t += 0.01;
  }
  state.counters["components_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * state.range(0)), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(BM_VesselRhsCalm);
BENCHMARK(BM_VesselRhsIrregularSea200);
BENCHMARK(BM_WaveExcitation)->Arg(50)->Arg(200);
BENCHMARK_MAIN();
