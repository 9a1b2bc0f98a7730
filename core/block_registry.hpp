#pragma once
// The catalogue of block types a scenario can name, and the factory for the shared environment.
// core/ knows no concrete vessel, ice or gear block: tools/ registers every module's blocks.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/block.hpp"
#include "core/param_reader.hpp"
#include "core/water_kinematics.hpp"

namespace icesim::core {

// What a factory may use while building: the shared environment and run-wide settings.
struct BuildContext {
  std::shared_ptr<const WaterKinematics> water;  // null when the scenario has no water
  std::uint64_t seed = 1;
  std::string scenario_dir;  // relative file names in the scenario are resolved from here
  double duration_s = 0.0;
  double step_s = 0.0;  // the fixed step, or 0 for adaptive methods

  std::string resolve_path(const std::string& file) const;
};

using BlockFactory = std::function<std::unique_ptr<Block>(
    const std::string& name, const ParamReader& params, BuildContext& context)>;
// Builds the water from the scenario's `environment` section (absent: reader is null).
using EnvironmentFactory = std::function<std::shared_ptr<const WaterKinematics>(
    const ParamReader* environment, BuildContext& context)>;

class BlockRegistry {
 public:
  void add(const std::string& type, std::string description, BlockFactory factory);
  const BlockFactory* find(const std::string& type) const;
  std::vector<std::string> types() const;
  const std::string& description(const std::string& type) const;

  void set_environment(EnvironmentFactory f) { environment_ = std::move(f); }
  const EnvironmentFactory& environment() const { return environment_; }

 private:
  struct Entry {
    std::string description;
    BlockFactory factory;
  };
  std::map<std::string, Entry> entries_;
  EnvironmentFactory environment_;
};

// Registers the blocks that live in core/ (rigid_body).
void register_core_blocks(BlockRegistry& registry);

}  // namespace icesim::core
