#include "gear/register_gear_blocks.hpp"

#include "gear/cable_block.hpp"

namespace icesim::gear {

void register_gear_blocks(core::BlockRegistry& registry) {
  registry.add("cable",
               "lumped-mass cable (Hall & Goupee 2015): axial EA + Kelvin-Voigt damping, Morison "
               "drag and added mass, buoyancy, seabed contact, top winch, water-entry point",
               [](const std::string& name, const core::ParamReader& r, core::BuildContext& ctx) {
                 return std::make_unique<CableBlock>(name, CableParams::read(r), ctx.water);
               });
}

}  // namespace icesim::gear
