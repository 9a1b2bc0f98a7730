#pragma once
// Scenario files: YAML, SI units, angles in degrees (docs/scenario.md documents every key).
// Loading parses the file, applies --set overrides, validates every value, builds and wires the
// blocks, and refuses unknown keys, all before anything is run or written.
#include <memory>
#include <string>
#include <vector>

#include "core/block_registry.hpp"
#include "core/simulation.hpp"
#include "core/system.hpp"

namespace icesim::core {

struct Scenario {
  std::string file;
  SimulationSettings settings;
  std::unique_ptr<System> system;
  BuildContext context;
  std::string resolved_yaml;   // every value used, defaults included
  std::string overrides_text;  // the --set overrides, one per line
  std::string description;
};

// Applies "key.path=value" overrides to a parsed document. Paths: blocks[0].mass (by index) or
// blocks.body.mass (a list element by its `name:`, or its `type:` when it has no name).
void apply_overrides(YAML::Node& doc, const std::vector<std::string>& overrides,
                     ParamSource& source);

Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides,
                       const BlockRegistry& registry);
// The same from YAML text (tests); `name` stands for the file in messages.
Scenario load_scenario_text(const std::string& text, const std::string& name,
                            const std::vector<std::string>& overrides,
                            const BlockRegistry& registry, const std::string& base_dir = "");

}  // namespace icesim::core
