#pragma once
// Reads a LoadingCondition (hydro/body_plan.hpp) from a YAML map. Keys (docs/strip_theory.md,
// "Loading condition"): draught_m (required), kg_m (required), trim_m, mass_kg, lcg_m,
// roll_radius_of_gyration_m, pitch_radius_of_gyration_m, yaw_radius_of_gyration_m,
// water_depth_m (a number or .inf), water_density_kg_m3, gravity_m_s2. Unknown keys are errors so a
// misspelt key never silently falls back to a default.
#include <string>

#include "hydro/body_plan.hpp"

namespace icesim::hydro {

// Throws core::InputError naming the file, line:column and key ("file:3:1: loading.kg_m: expected a
// number, got 'x'") for I/O, syntax, unknown keys, missing required keys and invalid values.
LoadingCondition load_loading_condition(const std::string& path);

}  // namespace icesim::hydro
