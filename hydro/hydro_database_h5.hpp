#pragma once
// icesim's own HDF5 hydrodynamic database (layout in docs/hydro_database.md). Dataset names follow
// WEC-Sim/BEMIO (/simulation_parameters, /hydro_coeffs/added_mass/all, ...), but every value is
// dimensional SI and every dataset carries a `units` attribute.
#include <filesystem>

#include "hydro/hydro_database.hpp"

namespace icesim::hydro {

// Validates the database, writes it to `path`.part and renames it to `path` when complete, so an
// interrupted write never leaves a file that looks finished. Throws core::RunError on I/O failure.
void write_hydro_database_h5(const HydroDatabase& db, const std::filesystem::path& path);

// Reads and validates a database. Throws core::InputError naming the file and the missing dataset
// or the shape that was expected.
HydroDatabase read_hydro_database_h5(const std::filesystem::path& path);

}  // namespace icesim::hydro
