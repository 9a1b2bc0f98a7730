#pragma once
// Parameters of the ice-field block (`type: ice_field`, every key in docs/floes.md): where the
// floes come from (generated inline or read from CSV), the ice density, the floe hydrodynamics
// options, the hold interval of the hydrodynamic forces and the initial drift.
#include <string>

#include "core/block_registry.hpp"
#include "core/param_reader.hpp"
#include "core/polygon.hpp"
#include "core/types.hpp"
#include "hydro/floe_hydrodynamics.hpp"
#include "ice/active_region.hpp"
#include "ice/contact_settings.hpp"
#include "ice/detection_regions.hpp"
#include "ice/floe_field.hpp"
#include "ice/floe_field_generator.hpp"

namespace icesim::ice {

enum class FloeFieldSource { kGenerate, kFile };

struct IceFieldParams {
  FloeFieldSource source = FloeFieldSource::kGenerate;
  FloeFieldParams generate;                  // field.generate.*
  core::Vec2 offset_m = core::Vec2::Zero();  // field.generate.offset: shifts the field
  std::string file;                          // field.file (resolved against the scenario)
  double density_kg_m3 = 900.0;              // density
  hydro::FloeHydroParams hydro;              // drag, added mass, panel size, ...
  double hydro_interval_s = 0.0;             // hydro_interval: 0 = every evaluation
  bool hold_restoring_correction = true;     // hydro_hold_correction: linear restoring on the hold
  core::Vec3 drift_velocity_m_s = core::Vec3::Zero();  // drift_velocity: initial, global frame
  // start_with_the_water: at t = 0 the floes ride the waves (heave at the surface, drift plus
  // orbital velocity) instead of floating level at rest relative to the drift; floes entering
  // the active region always do.
  bool start_with_the_water = false;
  bool record_states = true;     // record_states: write the floe states (13 N columns) every output
  bool contact_enabled = false;  // contact: present -> floe-floe (and floe-hull) contact on
  ContactSettings contact;       // contact.ice_ice, contact.ice_hull, contact.safety_factor
  std::string hull_mesh_file;    // hull.mesh: body-frame hull mesh (STL/OBJ), resolved
  std::vector<DetectionRegion> regions;  // regions: floe counts in the hull_pose frame
  // stop_when_empty: {regions: [...], after: s}: end the run once every listed region is empty
  // (the field has passed the ship), checked at accepted steps from `after` on.
  std::vector<std::size_t> stop_regions;  // indices into `regions`
  double stop_after_s = 0.0;
  ActiveRegion active;  // active_region: only the floes inside are simulated (ice/active_region)

  void validate() const;  // throws core::InputError naming the key
  // Reads the block's mapping; the generator's seed defaults to the run seed.
  static IceFieldParams read(const core::ParamReader& r, const core::BuildContext& context);
};

// The floe outlines and thicknesses the parameters describe (generated, offset, or read).
FloeField make_floe_field(const IceFieldParams& p);

}  // namespace icesim::ice
