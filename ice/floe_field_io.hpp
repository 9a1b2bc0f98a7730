#pragma once
// Floe fields as CSV: header "floe_id,thickness,x,y", then one row per vertex in global
// coordinates (m), each floe's rows contiguous and counter-clockwise. Format in docs/ice_field.md.
#include <filesystem>

#include "ice/floe_field.hpp"

namespace icesim::ice {

// Writes with 17 significant digits so that reading gives back the same doubles. Failures are
// core::RunError.
void write_floe_field_csv(const std::filesystem::path& path, const FloeField& field);

// Throws core::InputError naming the file, the line and what was expected for a wrong header, a
// row without four values, a non-numeric or out-of-range value, a floe whose rows are not
// contiguous or disagree on thickness, and a floe with fewer than 3 vertices, clockwise vertices
// or a non-convex outline.
FloeField read_floe_field_csv(const std::filesystem::path& path);

}  // namespace icesim::ice
