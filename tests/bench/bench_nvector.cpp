// Integrator overhead per step with SUNDIALS's serial N_Vector versus icesim's fast N_Vector
// (core/fast_nvector), on 7800 states (600 floes x 13) with a trivial right-hand side, so that
// what is timed is the integrator and its vector operations. A hand-written Heun loop over raw
// arrays is the floor. Counters: us_per_step and ns_per_state_step.
//
// Note: SUNDIALS 6.4 ERKStep treats the Heun-Euler table as first-same-as-last (a bug fixed in
// 6.7.0), so ERKStep "Heun" evaluates f once per step; ARKStep in explicit mode computes true
// Heun (two evaluations). Both are measured.
#include <arkode/arkode_arkstep.h>
#include <arkode/arkode_erkstep.h>
#include <benchmark/benchmark.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <cstdlib>
#include <ctime>
#include <vector>

#include "core/fast_nvector.hpp"

namespace {

constexpr sunindextype kStates = 7800;
constexpr double kStep = 1e-3;

// dx/dt = 1 - x: trivial, and it relaxes to 1 instead of decaying into subnormal numbers over
// millions of benchmark steps.
int relax_rhs(double, N_Vector y, N_Vector ydot, void*) {
  const double* x = N_VGetArrayPointer(y);
  double* d = N_VGetArrayPointer(ydot);
  const sunindextype n = N_VGetLength(y);
  for (sunindextype i = 0; i < n; ++i) d[i] = 1.0 - x[i];
  return 0;
}

enum class Vec { kSerial, kSerialFused, kFast, kFastBlocked };

N_Vector make(Vec kind, SUNContext ctx) {
  if (kind == Vec::kFast) return icesim::core::make_fast_nvector(kStates, ctx);
  if (kind == Vec::kFastBlocked) {
    return icesim::core::make_fast_nvector(kStates, ctx, {.blocked_sums = true});
  }
  N_Vector v = N_VNew_Serial(kStates, ctx);
  if (kind == Vec::kSerialFused) N_VEnableFusedOps_Serial(v, SUNTRUE);
  return v;
}

// This thread's CPU time in seconds (the machine is shared, so wall time would mislead).
double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Per step (or per call for the single-op benchmarks), from CPU time over the timed loop.
void set_counters(benchmark::State& state, double cpu_s) {
  const auto it = static_cast<double>(state.iterations());
  state.counters["us_per_step"] = cpu_s * 1e6 / it;
  state.counters["ns_per_state_step"] = cpu_s * 1e9 / (it * static_cast<double>(kStates));
}

class Sundials {
 public:
  Sundials() {
    if (SUNContext_Create(nullptr, &ctx_) != 0) std::abort();
  }
  ~Sundials() { SUNContext_Free(&ctx_); }
  SUNContext ctx() const { return ctx_; }

 private:
  SUNContext ctx_ = nullptr;
};

void erk_heun(benchmark::State& state, Vec kind) {
  Sundials s;
  N_Vector y = make(kind, s.ctx());
  N_VConst(0.0, y);
  void* mem = ERKStepCreate(relax_rhs, 0.0, y, s.ctx());
  if (mem == nullptr || ERKStepSetTableNum(mem, ARKODE_HEUN_EULER_2_1_2) != ARK_SUCCESS ||
      ERKStepSetFixedStep(mem, kStep) != ARK_SUCCESS) {
    state.SkipWithError("ERKStep setup failed");
    return;
  }
  double t = 0.0;
  const double t0 = thread_cpu_s();
  for (auto _ : state) {
    if (ERKStepEvolve(mem, 1e30, y, &t, ARK_ONE_STEP) != ARK_SUCCESS) {
      state.SkipWithError("ERKStepEvolve failed");
      break;
    }
  }
  set_counters(state, thread_cpu_s() - t0);
  ERKStepFree(&mem);
  N_VDestroy(y);
}

void ark_heun(benchmark::State& state, Vec kind) {
  Sundials s;
  N_Vector y = make(kind, s.ctx());
  N_VConst(0.0, y);
  void* mem = ARKStepCreate(relax_rhs, nullptr, 0.0, y, s.ctx());
  if (mem == nullptr ||
      ARKStepSetTableNum(mem, ARKODE_DIRK_NONE, ARKODE_HEUN_EULER_2_1_2) != ARK_SUCCESS ||
      ARKStepSetFixedStep(mem, kStep) != ARK_SUCCESS) {
    state.SkipWithError("ARKStep setup failed");
    return;
  }
  double t = 0.0;
  const double t0 = thread_cpu_s();
  for (auto _ : state) {
    if (ARKStepEvolve(mem, 1e30, y, &t, ARK_ONE_STEP) != ARK_SUCCESS) {
      state.SkipWithError("ARKStepEvolve failed");
      break;
    }
  }
  set_counters(state, thread_cpu_s() - t0);
  ARKStepFree(&mem);
  N_VDestroy(y);
}

void BM_ErkHeun_Serial(benchmark::State& s) { erk_heun(s, Vec::kSerial); }
void BM_ErkHeun_SerialFused(benchmark::State& s) { erk_heun(s, Vec::kSerialFused); }
void BM_ErkHeun_Fast(benchmark::State& s) { erk_heun(s, Vec::kFast); }
void BM_ErkHeun_FastBlocked(benchmark::State& s) { erk_heun(s, Vec::kFastBlocked); }
void BM_ArkHeun_Serial(benchmark::State& s) { ark_heun(s, Vec::kSerial); }
void BM_ArkHeun_SerialFused(benchmark::State& s) { ark_heun(s, Vec::kSerialFused); }
void BM_ArkHeun_Fast(benchmark::State& s) { ark_heun(s, Vec::kFast); }
void BM_ArkHeun_FastBlocked(benchmark::State& s) { ark_heun(s, Vec::kFastBlocked); }
BENCHMARK(BM_ErkHeun_Serial);
BENCHMARK(BM_ErkHeun_SerialFused);
BENCHMARK(BM_ErkHeun_Fast);
BENCHMARK(BM_ErkHeun_FastBlocked);
BENCHMARK(BM_ArkHeun_Serial);
BENCHMARK(BM_ArkHeun_SerialFused);
BENCHMARK(BM_ArkHeun_Fast);
BENCHMARK(BM_ArkHeun_FastBlocked);

// The floor: Heun written by hand over raw arrays (two f evaluations, as true Heun).
void BM_HandHeun(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(kStates);
  std::vector<double> y(n, 0.0), k1(n), k2(n), tmp(n);
  const double h = kStep;
  const double t0 = thread_cpu_s();
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) k1[i] = 1.0 - y[i];
    for (std::size_t i = 0; i < n; ++i) tmp[i] = y[i] + h * k1[i];
    for (std::size_t i = 0; i < n; ++i) k2[i] = 1.0 - tmp[i];
    for (std::size_t i = 0; i < n; ++i) y[i] += 0.5 * h * (k1[i] + k2[i]);
    benchmark::DoNotOptimize(y.data());
    benchmark::ClobberMemory();
  }
  set_counters(state, thread_cpu_s() - t0);
}
BENCHMARK(BM_HandHeun);

// Single operations over 7800 entries, serial versus fast.
void op_linear_sum(benchmark::State& state, Vec kind) {
  Sundials s;
  N_Vector x = make(kind, s.ctx()), y = make(kind, s.ctx()), z = make(kind, s.ctx());
  N_VConst(1.0, x);
  N_VConst(2.0, y);
  const double t0 = thread_cpu_s();
  for (auto _ : state) {
    N_VLinearSum(0.3, x, 0.7, y, z);
    benchmark::ClobberMemory();
  }
  set_counters(state, thread_cpu_s() - t0);
  N_VDestroy(x);
  N_VDestroy(y);
  N_VDestroy(z);
}

void op_linear_combination3(benchmark::State& state, Vec kind) {
  Sundials s;
  N_Vector x[3] = {make(kind, s.ctx()), make(kind, s.ctx()), make(kind, s.ctx())};
  N_Vector z = make(kind, s.ctx());
  for (N_Vector v : x) N_VConst(1.0, v);
  double c[3] = {1.0, 0.5e-3, 0.5e-3};
  const double t0 = thread_cpu_s();
  for (auto _ : state) {
    N_VLinearCombination(3, c, x, z);
    benchmark::ClobberMemory();
  }
  set_counters(state, thread_cpu_s() - t0);
  for (N_Vector v : x) N_VDestroy(v);
  N_VDestroy(z);
}

void op_wrms_norm(benchmark::State& state, Vec kind) {
  Sundials s;
  N_Vector x = make(kind, s.ctx()), w = make(kind, s.ctx());
  N_VConst(1.0, x);
  N_VConst(2.0, w);
  const double t0 = thread_cpu_s();
  for (auto _ : state) benchmark::DoNotOptimize(N_VWrmsNorm(x, w));
  set_counters(state, thread_cpu_s() - t0);
  N_VDestroy(x);
  N_VDestroy(w);
}

void op_min_max(benchmark::State& state, Vec kind) {
  Sundials s;
  N_Vector x = make(kind, s.ctx());
  for (sunindextype i = 0; i < kStates; ++i) N_VGetArrayPointer(x)[i] = 1.0 + 1e-4 * (i % 97);
  const double t0 = thread_cpu_s();
  for (auto _ : state) {
    benchmark::DoNotOptimize(N_VMin(x));
    benchmark::DoNotOptimize(N_VMaxNorm(x));
  }
  set_counters(state, thread_cpu_s() - t0);
  N_VDestroy(x);
}

void BM_MinPlusMaxNorm_Serial(benchmark::State& s) { op_min_max(s, Vec::kSerial); }
void BM_MinPlusMaxNorm_Fast(benchmark::State& s) { op_min_max(s, Vec::kFast); }
BENCHMARK(BM_MinPlusMaxNorm_Serial);
BENCHMARK(BM_MinPlusMaxNorm_Fast);

void BM_LinearSum_Serial(benchmark::State& s) { op_linear_sum(s, Vec::kSerial); }
void BM_LinearSum_Fast(benchmark::State& s) { op_linear_sum(s, Vec::kFast); }
void BM_LinearCombination3_SerialFused(benchmark::State& s) {
  op_linear_combination3(s, Vec::kSerialFused);
}
void BM_LinearCombination3_Fast(benchmark::State& s) { op_linear_combination3(s, Vec::kFast); }
void BM_WrmsNorm_Serial(benchmark::State& s) { op_wrms_norm(s, Vec::kSerial); }
void BM_WrmsNorm_Fast(benchmark::State& s) { op_wrms_norm(s, Vec::kFast); }
void BM_WrmsNorm_FastBlocked(benchmark::State& s) { op_wrms_norm(s, Vec::kFastBlocked); }
BENCHMARK(BM_LinearSum_Serial);
BENCHMARK(BM_LinearSum_Fast);
BENCHMARK(BM_LinearCombination3_SerialFused);
BENCHMARK(BM_LinearCombination3_Fast);
BENCHMARK(BM_WrmsNorm_Serial);
BENCHMARK(BM_WrmsNorm_Fast);
BENCHMARK(BM_WrmsNorm_FastBlocked);

}  // namespace

BENCHMARK_MAIN();
