#include "core/block_registry.hpp"
#include "gear/register_gear_blocks.hpp"
#include "hydro/sea_state_reader.hpp"
#include "ice/register_ice_blocks.hpp"
#include "tools/cli.hpp"
#include "vessel/register_vessel_blocks.hpp"

namespace icesim::tools {

const core::BlockRegistry& block_catalog() {
  static const core::BlockRegistry registry = [] {
    core::BlockRegistry r;
    core::register_core_blocks(r);
    gear::register_gear_blocks(r);
    ice::register_ice_blocks(r);
    vessel::register_vessel_blocks(r);
    r.set_environment(hydro::make_environment);
    return r;
  }();
  return registry;
}

}  // namespace icesim::tools
