// Throughput of SeaState kinematics: 100 components at 1000 points (velocity, acceleration and
// dynamic pressure, Wheeler stretching), as points evaluated per second. A second benchmark runs
// the transposed loop order (components outer, points inner, accumulating into the output
// arrays) on the same data, to justify the order SeaState uses.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "hydro/sea_state.hpp"

using namespace icesim::hydro;

namespace {

constexpr std::size_t n_points = 1000;

SeaState make_sea(double depth) {
  WaveSpectrumParams sp;
  sp.hs_m = 3.0;
  sp.period_s = 10.0;
  RealisationParams rp;
  rp.components = 100;
  rp.seed = 42;
  rp.duration_s = 3600.0;
  rp.spreading_s = 10.0;
  SeaEnvironment env;
  env.depth_m = depth;
  return SeaState(sp, rp, env);
}

struct Points {
  std::vector<double> x, y, z, u, v, w, ax, ay, az, p;
  Points() {
    for (auto* a : {&x, &y, &z, &u, &v, &w, &ax, &ay, &az, &p}) a->resize(n_points);
    for (std::size_t i = 0; i < n_points; ++i) {
      // A 300 m x 300 m floe field, points from the surface to 10 m down.
      x[i] = 300.0 * static_cast<double>(i % 37) / 37.0;
      y[i] = 300.0 * static_cast<double>(i % 29) / 29.0;
      z[i] = -10.0 * static_cast<double>(i % 11) / 11.0;
    }
  }
};

void run_library(benchmark::State& state, double depth) {
  const SeaState sea = make_sea(depth);
  Points pt;
  double t = 0.0;
  for (auto _ : state) {
    sea.kinematics(t, pt.x, pt.y, pt.z, pt.u, pt.v, pt.w, pt.ax, pt.ay, pt.az, pt.p);
    benchmark::DoNotOptimize(pt.p.data());
    t += 0.01;
  }
  state.counters["points_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * n_points), benchmark::Counter::kIsRate);
  state.counters["point_components_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * n_points * 100), benchmark::Counter::kIsRate);
}

void BM_SeaStateKinematicsDeep(benchmark::State& s) {
  run_library(s, std::numeric_limits<double>::infinity());
}
void BM_SeaStateKinematicsDepth50m(benchmark::State& s) { run_library(s, 50.0); }

void BM_SeaStateElevation(benchmark::State& state) {
  const SeaState sea = make_sea(std::numeric_limits<double>::infinity());
  Points pt;
  double t = 0.0;
  for (auto _ : state) {
    sea.elevation(t, pt.x, pt.y, pt.u);
    benchmark::DoNotOptimize(pt.u.data());
    t += 0.01;
  }
  state.counters["points_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * n_points), benchmark::Counter::kIsRate);
}

// The transposed order, deep water, Wheeler: an elevation pass into a workspace, then
// components outer accumulating into the outputs.
void BM_ComponentsOuterReferenceDeep(benchmark::State& state) {
  const SeaState sea = make_sea(std::numeric_limits<double>::infinity());
  const WaveComponents& c = sea.components();
  const std::size_t nc = c.size();
  std::vector<double> kx(nc), ky(nc), cd(nc), sd(nc);
  for (std::size_t i = 0; i < nc; ++i) {
    cd[i] = std::cos(c.direction_rad[i]);
    sd[i] = std::sin(c.direction_rad[i]);
    kx[i] = c.k_rad_m[i] * cd[i];
    ky[i] = c.k_rad_m[i] * sd[i];
  }
  Points pt;
  std::vector<double> eta(n_points), ze(n_points);
  const double rho_g = 1025.0 * 9.80665;
  double t = 0.0;
  for (auto _ : state) {
    std::fill(eta.begin(), eta.end(), 0.0);
    for (std::size_t i = 0; i < nc; ++i)
      for (std::size_t p = 0; p < n_points; ++p)
        eta[p] += c.amplitude_m[i] * std::cos(kx[i] * pt.x[p] + ky[i] * pt.y[p] -
                                              c.omega_rad_s[i] * t + c.phase_rad[i]);
    for (std::size_t p = 0; p < n_points; ++p) {
      ze[p] = std::min(pt.z[p], eta[p]) - eta[p];
      pt.u[p] = pt.v[p] = pt.w[p] = pt.ax[p] = pt.ay[p] = pt.az[p] = pt.p[p] = 0.0;
    }
    for (std::size_t i = 0; i < nc; ++i) {
      const double aw = c.amplitude_m[i] * c.omega_rad_s[i];
      const double aw2 = aw * c.omega_rad_s[i];
      const double rga = rho_g * c.amplitude_m[i];
      for (std::size_t p = 0; p < n_points; ++p) {
        const double psi =
            kx[i] * pt.x[p] + ky[i] * pt.y[p] - c.omega_rad_s[i] * t + c.phase_rad[i];
        const double co = std::cos(psi), sn = std::sin(psi);
        const double e = std::exp(c.k_rad_m[i] * ze[p]);
        const double uh = aw * e * co, ah = aw2 * e * sn;
        pt.u[p] += uh * cd[i];
        pt.v[p] += uh * sd[i];
        pt.w[p] += aw * e * sn;
        pt.ax[p] += ah * cd[i];
        pt.ay[p] += ah * sd[i];
        pt.az[p] -= aw2 * e * co;
        pt.p[p] += rga * e * co;
      }
    }
    benchmark::DoNotOptimize(pt.p.data());
    t += 0.01;
  }
  state.counters["points_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * n_points), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(BM_SeaStateKinematicsDeep);
BENCHMARK(BM_SeaStateKinematicsDepth50m);
BENCHMARK(BM_SeaStateElevation);
BENCHMARK(BM_ComponentsOuterReferenceDeep);
BENCHMARK_MAIN();
