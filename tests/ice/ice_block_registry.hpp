#pragma once
// The block registry the ice tests build scenarios with: core blocks, the ice field, the sea
// state as the environment.
#include "core/block_registry.hpp"
#include "hydro/sea_state_reader.hpp"
#include "ice/register_ice_blocks.hpp"

namespace icesim::ice_testing {

inline core::BlockRegistry ice_registry() {
  core::BlockRegistry r;
  core::register_core_blocks(r);
  ice::register_ice_blocks(r);
  r.set_environment(hydro::make_environment);
  return r;
}

}  // namespace icesim::ice_testing
