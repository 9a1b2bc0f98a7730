#pragma once
// Registers the block types that live in ice/ ("ice_field") with the scenario builder.
#include "core/block_registry.hpp"

namespace icesim::ice {

void register_ice_blocks(core::BlockRegistry& registry);

}  // namespace icesim::ice
