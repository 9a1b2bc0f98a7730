#pragma once
// The cable throughput benchmark behind `icesim bench cable`: a 100 m pot line of N segments
// hanging from a fixed point into regular waves, integrated with fixed-step rk4 at 90 % of the
// cable's stable step through core::System and core::Integrator.
#include <iosfwd>

namespace icesim::gear {

struct CableBenchmarkResult {
  int segments = 0;
  int nodes = 0;
  long steps = 0;
  double step_s = 0.0;
  double simulated_s = 0.0;
  double wall_s = 0.0;
  double node_steps_per_s = 0.0;  // nodes x steps / wall time
  double real_time_factor = 0.0;  // simulated time / wall time
};

// Runs the benchmark and prints "node-steps/s: X" and "real-time factor: Y" to `out`.
CableBenchmarkResult run_cable_benchmark(int segments, double seconds);
CableBenchmarkResult run_cable_benchmark(int segments, double seconds, std::ostream& out);

}  // namespace icesim::gear
