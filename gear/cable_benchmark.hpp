#pragma once
// The cable throughput benchmark behind `icesim bench cable`: a 100 m pot line of N segments
// hanging from a fixed point into regular waves, integrated through core::System and
// core::Integrator with a fixed-step method: by default imex_ark324 (the axial terms implicit)
// at the smaller of 0.9 x the explicit part's stable step and kDefaultImexStep_s; explicit
// methods at 0.9 x the full stable step.
#include <iosfwd>
#include <string>

namespace icesim::gear {

struct CableBenchmarkResult {
  int segments = 0;
  int nodes = 0;
  long steps = 0;
  std::string method;
  double step_s = 0.0;
  double simulated_s = 0.0;
  double wall_s = 0.0;
  double node_steps_per_s = 0.0;  // nodes x steps / wall time
  double real_time_factor = 0.0;  // simulated time / wall time
};

// Runs the benchmark and prints "node-steps/s: X" and "real-time factor: Y" to `out`.
// step_s 0: chosen as above.
inline constexpr double kDefaultImexStep_s = 0.05;
CableBenchmarkResult run_cable_benchmark(int segments, double seconds);
CableBenchmarkResult run_cable_benchmark(int segments, double seconds, std::ostream& out,
                                         const std::string& method = "imex_ark324",
                                         double step_s = 0.0);

}  // namespace icesim::gear
