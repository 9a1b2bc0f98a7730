#pragma once
// Builds the shared sea state from a scenario's `environment` section (docs/waves.md):
//   environment: {water: {depth, density, gravity}, current: {velocity}, waves: {...}}
// Absent sections mean deep, calm water of density 1025 kg/m3 without current.
#include <memory>

#include "core/block_registry.hpp"
#include "hydro/sea_state.hpp"
#include "hydro/wave_realisation.hpp"
#include "hydro/wave_spectrum.hpp"

namespace icesim::hydro {

struct SeaStateSpec {
  SeaEnvironment environment;
  bool has_waves = false;
  WaveSpectrumParams spectrum;
  RealisationParams realisation;
};

// Reads and validates the keys (errors name file, line, column and key). `duration_s` is the
// run's duration, so the realisation does not repeat within it.
SeaStateSpec read_sea_state_spec(const core::ParamReader* environment, std::uint64_t run_seed,
                                 double duration_s);
std::shared_ptr<const SeaState> make_sea_state(const SeaStateSpec& spec);

// The environment factory for the scenario builder.
std::shared_ptr<const core::WaterKinematics> make_environment(const core::ParamReader* environment,
                                                              core::BuildContext& context);

}  // namespace icesim::hydro
