#pragma once
// The contact benchmark behind `icesim bench contact --floes N --concentration C [--steps S]
// [--settle K] [--threads T]`: a generated field of N floes (10 m nominal, 0.5 m thick, +/-20 %) at
// concentration C, compacted so that every floe touches its neighbours and held together by a
// confining body force, in calm water with seeded random drift velocities, the
// floes' heave, roll and pitch restored by the exact linearised calm-water hydrostatics of a
// prism, integrated with a fixed step (semi-implicit Euler, one contact evaluation per step).
// Reports floe-steps per core-second and where the time goes (docs/contact.md, "Benchmark").
#include <cstddef>
#include <string>

namespace icesim::ice {

struct ContactBenchmarkResult {
  std::size_t floes = 0;
  double concentration = 0.0;
  std::size_t steps = 0;
  int threads = 1;
  double step_s = 0.0;            // integration step used (the pipeline's stable step, <= 10 ms)
  double wall_s = 0.0;            // timed steps only (field generation and warm-up excluded)
  double cpu_s = 0.0;             // process CPU time of the timed steps (all threads)
  double floe_steps_per_s = 0.0;  // floes * steps / wall_s
  double floe_steps_per_core_s = 0.0;  // floes * steps / cpu_s (per core-second)
  double ns_per_floe_step = 0.0;       // CPU time per floe-step
  // Split of wall time (s): pipeline phases and the integrator.
  double pose_s = 0.0, broadphase_s = 0.0, narrowphase_s = 0.0, hull_s = 0.0, reduce_s = 0.0,
         commit_s = 0.0, integration_s = 0.0;
  double mean_candidate_pairs = 0.0;       // per step
  double mean_pairs_apart_by_bound = 0.0;  // per step: candidates kept apart by the motion bound
  double mean_contacts = 0.0;              // floe-floe contacts per step
  double max_heave_m = 0.0;                // largest |z - z_eq| at the end (sanity)
  std::size_t settle_steps = 0;            // untimed steps before the timed ones
  std::string narrowphase_isa;             // the common-plane kernels this CPU runs (baseline, avx)
  // Contacts per floe-step over the first and the last tenth of the timed steps: the pack settles
  // for thousands of steps (docs/contact.md, "The fifth round"), and a figure taken while it
  // still settles is not that of the settled pack.
  double contacts_per_floe_first_tenth = 0.0, contacts_per_floe_last_tenth = 0.0;
  // True when those differ by more than 5 % of the larger: the report then says so.
  bool pack_still_settling() const;

  // Human-readable report; its first line is "floe-steps/s: X per core (threads: T)".
  std::string report() const;
};

inline constexpr std::size_t kDefaultContactSettleSteps = 100;

// Throws core::InputError for floes < 2, steps < 1, threads < 1 or a concentration outside the
// generator's range (0.01 .. 0.90). settle_steps untimed steps come first (the pack settles, the
// buffers reach their size).
ContactBenchmarkResult run_contact_benchmark(std::size_t floes, double concentration,
                                             std::size_t steps, int threads,
                                             std::size_t settle_steps = kDefaultContactSettleSteps);

}  // namespace icesim::ice
