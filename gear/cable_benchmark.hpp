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
  // IMEX: Newton iterations (over all implicit stages) per step, Newton convergence failures,
  // Jacobian setups.
  double newton_per_step = 0.0;
  long newton_failures = 0, linear_setups = 0;
  // Accuracy: the top tension sampled every kSampleInterval_s, against the same run at 1/8 of
  // the step (NaN when the reference is not run).
  double reference_step_s = 0.0;
  double tension_rms = 0.0, reference_tension_rms = 0.0;
  double rms_relative_error = 0.0;  // |rms - reference rms| / reference rms
  double max_relative_error = 0.0;  // max |T - T_ref| / reference rms
};

struct CableBenchmarkOptions {
  std::string method = "imex_ark324";
  double step_s = 0.0;              // 0: chosen as above
  bool reference = true;            // also run the 1/8-step reference (not timed)
  bool block_stage_solvers = true;  // false: DQ band fallback for the Newton systems
  // IMEX: the Newton iteration's tolerances (core::IntegratorSettings); the reference always
  // uses relative 1e-9, absolute 1e-11. 1e-4 / 1e-6 (1 um on the node positions) converges the
  // stage solves well below the step's own error: at N = 100 the tension RMS error against the
  // reference is 2.4e-4 with them and 3.0e-4 with 1e-6 / 1e-9, for 7.4 instead of 10.3 Newton
  // iterations per step (docs/gear.md).
  double relative_tolerance = 1e-4;
  double absolute_tolerance = 1e-6;
  double bending_stiffness_n_m2 = 0.0;  // EI of the rope (0: none, the default line)
  // IMEX: deduce the implicit stage derivatives from the Newton solutions
  // (core::IntegratorSettings::deduce_implicit_rhs; the reference always evaluates them).
  bool deduce_implicit_rhs = true;
  // IMEX: Newton matrix refreshed at the current iterate before a stage's 5th linear solve
  // (core::IntegratorSettings::jacobian_refresh_iteration; 0: never; the reference: never).
  // At N = 100 it removes every steady-state Newton failure (docs/gear.md).
  int jacobian_refresh_iteration = 5;
};
inline constexpr double kSampleInterval_s = 0.1;

// Runs the benchmark and prints "node-steps/s: X", "real-time factor: Y", the Newton iterations
// per step and the top tension's error against the reference to `out`.
// step_s 0: chosen as above.
inline constexpr double kDefaultImexStep_s = 0.05;
CableBenchmarkResult run_cable_benchmark(int segments, double seconds);
CableBenchmarkResult run_cable_benchmark(int segments, double seconds, std::ostream& out,
                                         const CableBenchmarkOptions& options = {});

}  // namespace icesim::gear
