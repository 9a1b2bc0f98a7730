#pragma once
// Registers the gear module's block types ("cable") with the scenario's block registry.
#include "core/block_registry.hpp"

namespace icesim::gear {

void register_gear_blocks(core::BlockRegistry& registry);

}  // namespace icesim::gear
