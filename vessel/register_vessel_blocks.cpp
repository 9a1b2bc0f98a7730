#include "vessel/register_vessel_blocks.hpp"

#include "vessel/cummins_vessel_block.hpp"

namespace icesim::vessel {

void register_vessel_blocks(core::BlockRegistry& registry) {
  registry.add("vessel",
               "6-DOF Cummins-equation vessel (state-space radiation, first-order wave "
               "excitation, resistance, PI speed and PID heading control, LOS waypoints, towing "
               "carriage)",
               [](const std::string& name, const core::ParamReader& r, core::BuildContext& ctx) {
                 return std::make_unique<CumminsVesselBlock>(name, VesselParams::read(r, ctx),
                                                             ctx.water);
               });
}

}  // namespace icesim::vessel
