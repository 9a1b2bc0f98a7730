// What the ice-field block records: states by default, only outputs with record_states: false.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <string>

#include "core/block_registry.hpp"
#include "core/recorder.hpp"
#include "core/scenario.hpp"
#include "core/simulation.hpp"
#include "hydro/sea_state_reader.hpp"
#include "ice/register_ice_blocks.hpp"

namespace icesim {
namespace {

const char* kScenario = R"(simulation:
  duration: 0.2
  output_interval: 0.1
  integrator: {method: rk4, step: 0.05}
environment: {}
blocks:
  - type: ice_field
    name: ice
    field:
      generate: {width: 30, length: 30, concentration: 0.4, floe_size: 8, thickness: 0.4}
)";

bool has_dataset(const std::string& file, const std::string& path) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(f, 0);
  const bool found = H5Lexists(f, "/ice", H5P_DEFAULT) > 0 &&
                     H5Lexists(f, "/ice/state", H5P_DEFAULT) > 0 &&
                     H5Lexists(f, path.c_str(), H5P_DEFAULT) > 0;
  H5Fclose(f);
  return found;
}

std::string run(const std::vector<std::string>& sets, const std::string& name) {
  core::BlockRegistry reg;
  core::register_core_blocks(reg);
  ice::register_ice_blocks(reg);
  reg.set_environment(hydro::make_environment);
  core::Scenario sc = core::load_scenario_text(kScenario, "rec.yaml", sets, reg);
  const std::string file = ::testing::TempDir() + "/" + name;
  core::Recorder rec(file, *sc.system, core::RunMetadata{});
  core::run_simulation(*sc.system, sc.settings, &rec, nullptr);
  rec.finish(0.0);
  return file;
}

TEST(IceFieldRecording, StatesAreRecordedUnlessSwitchedOff) {
  const std::string with = run({}, "with_states.h5");
  const std::string without = run({"blocks[0].record_states=false"}, "without_states.h5");
  EXPECT_TRUE(has_dataset(with, "/ice/state/floe_position"));
  EXPECT_FALSE(has_dataset(without, "/ice/state/floe_position"));
  // The outputs are still there.
  const hid_t f = H5Fopen(without.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GT(H5Lexists(f, "/ice/mean_speed", H5P_DEFAULT), 0);
  H5Fclose(f);
  std::filesystem::remove(with);
  std::filesystem::remove(without);
}

}  // namespace
}  // namespace icesim
