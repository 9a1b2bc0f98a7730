#pragma once
// Registers the vessel module's block types (type "vessel") with the catalogue.
#include "core/block_registry.hpp"

namespace icesim::vessel {

void register_vessel_blocks(core::BlockRegistry& registry);

}  // namespace icesim::vessel
