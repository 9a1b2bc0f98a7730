#include "ice/register_ice_blocks.hpp"

#include "ice/ice_field_block.hpp"
#include "ice/ice_field_params.hpp"

namespace icesim::ice {

void register_ice_blocks(core::BlockRegistry& registry) {
  registry.add("ice_field",
               "a field of rigid ice floes in waves and current (pressure integration, added "
               "mass, Morison drag)",
               [](const std::string& name, const core::ParamReader& r, core::BuildContext& c) {
                 return std::make_unique<IceFieldBlock>(name, IceFieldParams::read(r, c), c.water);
               });
}

}  // namespace icesim::ice
