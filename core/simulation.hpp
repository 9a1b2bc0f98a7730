#pragma once
// The run loop: integrate the system from 0 to the duration, apply events between steps, sample
// outputs at a fixed interval into the recorder, and stop with a RunError (never writing NaNs)
// when the state stops being finite.
#include <cstdint>
#include <string>

#include "core/integrator.hpp"
#include "core/progress.hpp"
#include "core/recorder.hpp"
#include "core/system.hpp"

namespace icesim::core {

struct SimulationSettings {
  double duration_s = 10.0;
  double output_interval_s = 0.1;
  IntegratorSettings integrator;
  std::uint64_t seed = 1;
};

struct RunSummary {
  double end_time_s = 0.0;
  double wall_time_s = 0.0;
  IntegratorStats stats;
  bool stopped_early = false;
  std::string stop_message;
};

// Refuses (InputError) a fixed step above the stable limit the blocks imply.
void check_stable_step(const System& system, const IntegratorSettings& s);

RunSummary run_simulation(System& system, const SimulationSettings& settings, Recorder* recorder,
                          ProgressBar* progress);

}  // namespace icesim::core
