#pragma once
// The cable throughput benchmark behind `icesim bench cable`: a 100 m pot line of N segments
// hanging from a fixed point into regular waves, integrated through core::System and
// core::Integrator. By default cvode_bdf (CVODE's BDF, at most order 2) with error-controlled
// steps and the cable's own block-tridiagonal Newton solver; also the adaptive IMEX methods
// (imex_ark324_adaptive, imex_ark436_adaptive) and the fixed-step ones: imex_ark324 (the
// axial terms implicit) at the smaller of 0.9 x the explicit part's stable step and
// kDefaultImexStep_s, explicit methods at 0.9 x the full stable step. Adaptive runs sample the
// top tension from the dense output; the accuracy reference is always fixed-step imex_ark324.
// The line starts straight and unstretched; by default it first settles for kDefaultSettle_s,
// untimed, with the reference's method (CableBenchmarkOptions::settle_s), and the timed run and
// the reference both start from that state and time, so the figures are those of the line
// hanging in the waves rather than of the artificial release.
#include <iosfwd>
#include <string>
#include <vector>

namespace icesim::gear {

struct CableBenchmarkResult {
  int segments = 0;
  int nodes = 0;
  long steps = 0;
  std::string method;
  double step_s = 0.0;
  double settle_s = 0.0;     // where the timed run and the reference start (0: not settled)
  long settle_steps = 0;     // the settling phase's steps (untimed)
  double simulated_s = 0.0;  // timed: from settle_s to settle_s + seconds
  double wall_s = 0.0;
  double node_steps_per_s = 0.0;  // nodes x steps / wall time
  double real_time_factor = 0.0;  // simulated time / wall time
  // IMEX and CVODE: Newton iterations (over all implicit stages) per step, Newton convergence
  // failures, Jacobian setups.
  double newton_per_step = 0.0;
  long newton_failures = 0, linear_setups = 0;
  // Accuracy: the top tension sampled every kSampleInterval_s, against a fixed-step run at 1/8
  // of the step (adaptive methods: imex_ark324 at 1/8 of kDefaultImexStep_s) with tight Newton
  // tolerances (zero when the reference is not run).
  double reference_step_s = 0.0;
  double tension_rms = 0.0, reference_tension_rms = 0.0;
  double rms_relative_error = 0.0;  // |rms - reference rms| / reference rms
  double max_relative_error = 0.0;  // max |T - T_ref| / reference rms
  double max_error_time_s = 0.0;    // the sample time of that largest deviation (from t = 0)
  // The top tension samples (N) at settle_s + k kSampleInterval_s, k = 1, 2, ..., of the timed
  // run and of the reference (empty when it is not run).
  std::vector<double> tension, reference_tension;
};

// Adaptive defaults (N = 100, docs/gear.md): absolute tolerances 0.1 mm on the positions and
// 1 mm/s on the velocities, and a relative one small enough that they rule (1e-5 of the 98 m
// depth is 1 mm). Fixed step: the Newton iteration's tolerances (see relative_tolerance).
inline constexpr double kAdaptiveRelativeTolerance = 1e-5;
inline constexpr double kAdaptiveAbsoluteTolerance = 1e-4;
inline constexpr double kAdaptiveVelocityTolerance = 1e-3;
inline constexpr double kFixedRelativeTolerance = 1e-4;
inline constexpr double kFixedAbsoluteTolerance = 1e-6;
inline constexpr int kDefaultBdfMaxOrder = 2;

// The untimed settling phase's default duration: past the start's snap and transients (233 of
// the 494 adaptive steps of 10 s from the release); after it the steps per simulated second
// match the later part of a long run from the release (docs/gear.md).
inline constexpr double kDefaultSettle_s = 10.0;

struct CableBenchmarkOptions {
  std::string method = "cvode_bdf";
  double step_s = 0.0;      // fixed step (0: chosen as above); adaptive: initial step
  double max_step_s = 0.0;  // adaptive: largest step (0: 0.9 x the explicit part's)
  bool reference = true;    // also run the 1/8-step reference (not timed)
  // Untimed settling from the straight, unstretched line (0: none, the timed run starts there):
  // fixed-step imex_ark324 at min(0.9 x the explicit part's stable step, kDefaultImexStep_s) / 8
  // with the reference's tight Newton tolerances, whatever the timed method.
  double settle_s = kDefaultSettle_s;
  bool block_stage_solvers = true;  // false: DQ band fallback for the Newton systems
  // The tolerances (0: the defaults above). Fixed-step IMEX: the Newton iteration's only; the
  // reference always uses relative 1e-9, absolute 1e-11. 1e-4 / 1e-6 (1 um on the node
  // positions) converges the stage solves well below the step's own error: at N = 100 the
  // tension RMS error against the reference is 2.4e-4 with them and 3.0e-4 with 1e-6 / 1e-9,
  // for 7.4 instead of 10.3 Newton iterations per step (docs/gear.md). Adaptive: the local
  // error test's (and, scaled by the methods, the Newton iteration's); absolute_tolerance is the
  // positions' (and the top length's and hauled mass's), velocity_absolute_tolerance the node
  // velocities'.
  double relative_tolerance = 0.0;
  double absolute_tolerance = 0.0;
  double velocity_absolute_tolerance = 0.0;
  int max_order = 0;                    // cvode_bdf: the largest BDF order (0: kDefaultBdfMaxOrder)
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
