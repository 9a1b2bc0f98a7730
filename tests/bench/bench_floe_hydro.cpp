// Throughput of the floe hydrodynamics:
// (1) force evaluations per second for one hexagonal floe (10 m across, 1 m thick) in a
//     100-component JONSWAP sea, panel model at the default 2 m panels and as built (no
//     refinement), and the local-plane model;
// (2) floe-evaluations per second per core of FloeHydrodynamics::compute for N = 1000 generated
//     10 m floes, panel (as built, ~20 panels a floe) vs local_plane, 50 and 100 components;
// (3) the whole ice-field block right-hand side with contact on, 70 % concentration, 300 m x 300 m
//     of 10 m floes: outputs() (the contact pipeline) and derivatives() (hydrodynamics and rigid
//     body rates, recomputed at every evaluation), as ns per floe-evaluation.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <vector>

#include "hydro/floe_hydrodynamics.hpp"
#include "hydro/sea_state.hpp"
#include "ice/floe_field_generator.hpp"
#include "ice/floe_shape.hpp"
#include "ice/ice_field_block.hpp"

using namespace icesim;

namespace {

std::shared_ptr<hydro::SeaState> make_sea(std::size_t components = 100) {
  hydro::WaveSpectrumParams sp;
  sp.hs_m = 3.0;
  sp.period_s = 10.0;
  hydro::RealisationParams rp;
  rp.components = components;
  rp.seed = 42;
  rp.duration_s = 3600.0;
  return std::make_shared<hydro::SeaState>(sp, rp, hydro::SeaEnvironment{});
}

hydro::FloeHydroModel model_of(std::int64_t m) {
  return m == 0 ? hydro::FloeHydroModel::panel : hydro::FloeHydroModel::local_plane;
}

// range(0): 0 = panel, 1 = local_plane; range(1): panel size (m).
void floe_force(benchmark::State& state) {
  const auto sea = make_sea();
  std::vector<core::Vec2> hex;
  for (int i = 0; i < 6; ++i)
    hex.emplace_back(5.0 * std::cos(i * M_PI / 3), 5.0 * std::sin(i * M_PI / 3));
  const ice::FloeShape shape(hex, 1.0, 900.0);
  hydro::FloeHydroParams p;
  p.model = model_of(state.range(0));
  p.panel_size_m = static_cast<double>(state.range(1));
  hydro::FloeHydrodynamics h(*sea, p);
  h.add_floe({shape.mesh(), shape.outline_m(), shape.thickness_m(), shape.mass_kg()});
  std::vector<double> pos{0.0, 0.0, shape.free_floating_centre_height_m(1025.0)}, q{1, 0, 0, 0},
      v{0.1, 0.0, 0.0}, w{0.0, 0.0, 0.0}, f(3), m(3);
  double t = 0.0;
  for (auto _ : state) {
    h.compute(t, pos, q, v, w, f, m);
    benchmark::DoNotOptimize(f.data());
    t += 0.01;
  }
  state.counters["panels"] = static_cast<double>(h.panel_count());
  state.counters["floe_evals_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(floe_force)
    ->Args({0, 0})
    ->Args({0, 2})
    ->Args({1, 0})
    ->ArgNames({"local_plane", "panel_m"});

ice::FloeField make_field(double width_m, double concentration) {
  ice::FloeFieldParams fp;
  fp.width_m = width_m;
  fp.length_m = width_m;
  fp.concentration = concentration;
  fp.floe_size_m = 10.0;
  fp.seed = 3;
  return ice::generate_floe_field(fp).field;
}

// range(0): 0 = panel (as built), 1 = local_plane; range(1): wave components. About 1000 floes.
void floe_set(benchmark::State& state) {
  const auto sea = make_sea(static_cast<std::size_t>(state.range(1)));
  const ice::FloeField field = make_field(400.0, 0.5);
  hydro::FloeHydroParams p;
  p.model = model_of(state.range(0));
  p.panel_size_m = 0.0;
  hydro::FloeHydrodynamics h(*sea, p);
  const std::size_t n = field.size();
  std::vector<double> pos(3 * n), q(4 * n, 0.0), v(3 * n, 0.0), w(3 * n, 0.0), f(3 * n), m(3 * n);
  core::Polygon2 outline;
  for (std::size_t i = 0; i < n; ++i) {
    field.outline(i, outline);
    const ice::FloeShape s(outline, field.thickness_m(i), 900.0);
    h.add_floe({s.mesh(), s.outline_m(), s.thickness_m(), s.mass_kg()});
    pos[3 * i] = s.outline_centroid_m().x();
    pos[3 * i + 1] = s.outline_centroid_m().y();
    pos[3 * i + 2] = s.free_floating_centre_height_m(1025.0);
    q[4 * i] = 1.0;
  }
  double t = 0.0;
  for (auto _ : state) {
    h.compute(t, pos, q, v, w, f, m);
    benchmark::DoNotOptimize(f.data());
    t += 0.01;
  }
  state.counters["floes"] = static_cast<double>(n);
  state.counters["panels_per_floe"] = static_cast<double>(h.panel_count()) / static_cast<double>(n);
  state.counters["floe_evals_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * static_cast<double>(n),
                         benchmark::Counter::kIsRate);
}
BENCHMARK(floe_set)
    ->Args({0, 50})
    ->Args({0, 100})
    ->Args({1, 50})
    ->Args({1, 100})
    ->ArgNames({"local_plane", "components"})
    ->Unit(benchmark::kMillisecond);

// range(0): 0 = panel (as built), 1 = local_plane; range(1): 0 = outputs() (contact) only,
// 1 = derivatives() (hydrodynamics + dynamics) only, 2 = both.
void block_rhs(benchmark::State& state) {
  const auto sea = make_sea(100);
  const ice::FloeField field = make_field(300.0, 0.7);
  ice::IceFieldParams p;
  p.hydro.model = model_of(state.range(0));
  p.hydro.panel_size_m = 0.0;
  p.contact_enabled = true;
  const ice::IceFieldBlock block("ice", field, p, sea);
  std::vector<double> x(block.state_size()), dx(x.size());
  block.initial_state(core::StateView(x, block.state_segments()));
  std::size_t out_size = 0;
  for (const core::PortInfo& port : block.output_ports())
    out_size = std::max(out_size, port.offset + port.width);
  std::vector<double> y(out_size);
  const std::vector<core::PortInfo> none;
  const int what = static_cast<int>(state.range(1));
  double t = 0.0;
  for (auto _ : state) {
    const core::StepContext c(t, t, 0.01, {}, none);
    const core::ConstStateView xv(x, block.state_segments());
    if (what != 1) block.outputs(c, xv, core::OutputView(y, block.output_ports()));
    if (what != 0) block.derivatives(c, xv, core::StateView(dx, block.state_segments()));
    benchmark::DoNotOptimize(dx.data());
    t += 0.01;
  }
  const double n = static_cast<double>(block.floe_count());
  state.counters["floes"] = n;
  state.counters["ns_per_floe_eval"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * n * 1e-9,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(block_rhs)
    ->ArgsProduct({{0, 1}, {0, 1, 2}})
    ->ArgNames({"local_plane", "part"})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
